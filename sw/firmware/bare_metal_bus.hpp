// sw::BusIo on the bare ARM: registers are volatile 32-bit loads and stores (MMU off: strongly
// ordered, so no barriers), blocks are memcpy from DDR, time comes from the core port's
// TIME_PS and an interrupt wait is WFI with the port's interrupt controller. This is the
// firmware's only target-specific code; the driver and the frame task are sw/'s own sources.
#pragma once
#include <cstdint>

#include "platform/soc/iss/port_map.hpp"
#include "sw/hal/bus_io.hpp"

namespace orbvp::fw {

class BareMetalBus : public sw::BusIo {
public:
    std::uint32_t read32(std::uint64_t address) override;
    void write32(std::uint64_t address, std::uint32_t value) override;
    void read_block(std::uint64_t address, void* data, std::size_t length) override;
    // Unmasks the line (and the timer for a finite timeout), then sleeps in WFI until the IRQ
    // handler saw the line or the timer.
    bool wait_for_interrupt(sw::InterruptLine line, double timeout_s) override;
    double now_seconds() override;
    // The core executes the work itself: its time is the instructions it took.
    void compute(std::uint64_t) override {}
};

// The core port's registers (platform/soc/iss/port_map.hpp).
std::uint32_t port_read(std::uint32_t offset);
void port_write(std::uint32_t offset, std::uint32_t value);
// The run's job, from the port's JOB window.
port::FirmwareJob read_job();
// extractor.engine=arm: the ORB configuration, from the port's ORB_JOB window.
port::FirmwareOrbJob read_orb_job();
std::uint64_t instructions_executed();
// What the IRQ handler does for wait_for_interrupt: notes the pending lines and masks them
// (the devices' lines are level-sensitive and stay high until the driver acknowledges them).
void note_interrupts();

}  // namespace orbvp::fw

// The IRQ handler startup.S calls: note_interrupts(). Weak, so a firmware can bring its own.
extern "C" void orbvp_irq_handler();

namespace orbvp::fw {}  // namespace orbvp::fw
