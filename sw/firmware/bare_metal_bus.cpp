#include "sw/firmware/bare_metal_bus.hpp"

#include <cstring>

#include "platform/soc/iss/port_map.hpp"

namespace orbvp::fw {
namespace {

// Lines the IRQ handler saw since a wait began.
volatile std::uint32_t g_seen = 0;

volatile std::uint32_t* reg(std::uint64_t address) {
    return reinterpret_cast<volatile std::uint32_t*>(std::uintptr_t(address));
}

std::uint64_t now_ps() {
    const std::uint32_t lo = port_read(port::TIME_PS_LO);
    return std::uint64_t(port_read(port::TIME_PS_HI)) << 32 | lo;
}

}  // namespace

std::uint32_t port_read(std::uint32_t offset) { return *reg(port::BASE + offset); }
void port_write(std::uint32_t offset, std::uint32_t value) { *reg(port::BASE + offset) = value; }

namespace {
template <class Job>
Job read_words(std::uint32_t offset) {
    Job job;
    auto* words = reinterpret_cast<std::uint32_t*>(&job);
    for (unsigned i = 0; i < sizeof job / 4; ++i) words[i] = port_read(offset + 4 * i);
    return job;
}
}  // namespace

port::FirmwareJob read_job() { return read_words<port::FirmwareJob>(port::JOB); }
port::FirmwareOrbJob read_orb_job() { return read_words<port::FirmwareOrbJob>(port::ORB_JOB); }

std::uint64_t instructions_executed() {
    const std::uint32_t lo = port_read(port::INSTRUCTIONS_LO);
    return std::uint64_t(port_read(port::INSTRUCTIONS_HI)) << 32 | lo;
}

std::uint32_t BareMetalBus::read32(std::uint64_t address) { return *reg(address); }
void BareMetalBus::write32(std::uint64_t address, std::uint32_t value) { *reg(address) = value; }
void BareMetalBus::read_block(std::uint64_t address, void* data, std::size_t length) {
    std::memcpy(data, reinterpret_cast<const void*>(std::uintptr_t(address)), length);
}

double BareMetalBus::now_seconds() { return double(now_ps()) * 1e-12; }

bool BareMetalBus::wait_for_interrupt(sw::InterruptLine line, double timeout_s) {
    const std::uint32_t bit = 1u << line, timer = 1u << port::IRQ_TIMER;
    std::uint32_t enable = bit;
    if (timeout_s != kForever) {
        const std::uint64_t at = now_ps() + std::uint64_t(timeout_s * 1e12);
        port_write(port::TIMER_AT_LO, std::uint32_t(at));
        port_write(port::TIMER_AT_HI, std::uint32_t(at >> 32));
        enable |= timer;
    }
    asm volatile("cpsid i" ::: "memory");  // no interrupt between the check and the WFI
    g_seen = 0;
    port_write(port::IRQ_ENABLE, enable);
    while (!(g_seen & (bit | timer))) {
        asm volatile("wfi" ::: "memory");                        // wakes on a pending line even with IRQs masked
        asm volatile("cpsie i\n\tnop\n\tcpsid i" ::: "memory");  // the handler runs here
    }
    asm volatile("cpsie i" ::: "memory");
    port_write(port::IRQ_ENABLE, 0);
    port_write(port::TIMER_AT_LO, 0);
    port_write(port::TIMER_AT_HI, 0);
    return g_seen & bit;
}

void note_interrupts() {
    const std::uint32_t pending = port_read(port::IRQ_STATUS);
    g_seen = g_seen | pending;
    port_write(port::IRQ_ENABLE, port_read(port::IRQ_ENABLE) & ~pending);
}

}  // namespace orbvp::fw

extern "C" __attribute__((weak)) void orbvp_irq_handler() { orbvp::fw::note_interrupts(); }
