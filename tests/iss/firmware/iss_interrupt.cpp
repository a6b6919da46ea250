// The interrupt and WFI: the camera's frame-ready interrupt taken into the IRQ vector (the
// handler reports its mode, CPSR.I and the interrupted mode from SPSR_irq), a wait the
// interrupt ends, and a wait the timer ends: simulated time passes, almost no instructions.
#include <cstdio>

#include "sw/camera_driver.hpp"
#include "sw/firmware/bare_metal_bus.hpp"

using namespace orbvp;

namespace {
volatile std::uint32_t g_cpsr = 0, g_spsr = 0, g_taken = 0;
}

extern "C" void orbvp_irq_handler() {
    std::uint32_t cpsr, spsr;
    asm volatile("mrs %0, cpsr\n\tmrs %1, spsr" : "=r"(cpsr), "=r"(spsr));
    g_cpsr = cpsr;
    g_spsr = spsr;
    g_taken = g_taken + 1;
    fw::note_interrupts();  // and masks the line: it stays high until acknowledged
}

int main() {
    const port::FirmwareJob job = fw::read_job();
    fw::BareMetalBus bus;
    const double t0 = bus.now_seconds();
    const std::uint64_t n0 = fw::instructions_executed();
    fw::port_write(port::IRQ_ENABLE, 1u << port::IRQ_CAMERA);
    asm volatile("cpsie i" ::: "memory");  // reset leaves IRQs masked
    while (!g_taken) asm volatile("wfi");
    asm volatile("cpsid i" ::: "memory");
    const double t1 = bus.now_seconds();
    const std::uint64_t n1 = fw::instructions_executed();
    std::printf("irq taken %lu: mode %02lx i %lu a %lu, interrupted mode %02lx i %lu\n",
                static_cast<unsigned long>(g_taken), static_cast<unsigned long>(g_cpsr & 0x1F),
                static_cast<unsigned long>(g_cpsr >> 7 & 1), static_cast<unsigned long>(g_cpsr >> 8 & 1),
                static_cast<unsigned long>(g_spsr & 0x1F), static_cast<unsigned long>(g_spsr >> 7 & 1));
    std::printf("wfi for the camera: %.6f s, %lu instructions\n", t1 - t0, static_cast<unsigned long>(n1 - n0));
    bus.write32(job.camera_base + sw::camera_reg::IRQ_ACK, 1);
    // No accelerator frame runs: the ORB line never rises, the timer ends the wait.
    const double t3 = bus.now_seconds();
    const std::uint64_t n3 = fw::instructions_executed();
    const bool came = bus.wait_for_interrupt(sw::IRQ_ORB, 2e-3);
    const double t2 = bus.now_seconds();
    const std::uint64_t n2 = fw::instructions_executed();
    std::printf("timeout wait: interrupt %d, %.6f s, %lu instructions\n", int(came), t2 - t3,
                static_cast<unsigned long>(n2 - n3));
    return 0;
}
