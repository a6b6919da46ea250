// sw::BusIo on the real chip under Linux, without SystemC: the driver's bus addresses are
// translated through mmap'ed windows (the accelerator's registers and Instruction Memory
// through a UIO device or /dev/mem, the DDR buffers it reads and writes through /dev/mem or a
// reserved-memory UIO map), and each interrupt line is a UIO device's blocking read.
//
//     LinuxMmioBus io({{0x40000000, 0x1000, "/dev/uio0", 0},          // orb.regs: UIO map 0
//                      {0x40001000, 0x400,  "/dev/uio0", 1 * page},   // orb.imem: UIO map 1
//                      {0x9f000000, 4 << 20, "/dev/mem", 0x9f000000}}, // output records
//                     {{IRQ_ORB, "/dev/uio0"}});
//     OrbDriver orb(io, 0x40000000, 0x40001000);
#pragma once
#include <string>
#include <vector>

#include "sw/hal/bus_io.hpp"
#include "sw/hal/mapped_window.hpp"
#include "sw/hal/uio_interrupt.hpp"

namespace orbvp::sw {

struct MmioWindowSpec {
    std::uint64_t bus_address = 0;  // where the driver addresses the window
    std::size_t size = 0;           // bytes
    std::string device;             // /dev/uioN, /dev/mem or any file
    std::uint64_t offset = 0;       // in the device: the physical address for /dev/mem, N x page size for UIO map N
};

struct InterruptSpec {
    InterruptLine line = IRQ_ORB;
    std::string device;           // /dev/uioN
    bool unmask_by_write = true;  // UIO's irqcontrol (see UioInterrupt)
};

class LinuxMmioBus : public BusIo {
public:
    // Maps every window and opens every interrupt; throws MmioError naming what failed.
    LinuxMmioBus(const std::vector<MmioWindowSpec>& windows, const std::vector<InterruptSpec>& interrupts);

    // 32-bit aligned accesses inside a window; anything else throws MmioError (a real bus
    // would answer it with a slave error or a fault).
    std::uint32_t read32(std::uint64_t address) override;
    void write32(std::uint64_t address, std::uint32_t value) override;
    // Word by word, since device memory may not take the unaligned or wide accesses of memcpy.
    void read_block(std::uint64_t address, void* data, std::size_t length) override;
    bool wait_for_interrupt(InterruptLine line, double timeout_s) override;
    double now_seconds() override;           // CLOCK_MONOTONIC
    void compute(std::uint64_t) override {}  // the CPU has already spent it

private:
    struct Window {
        std::uint64_t bus_address;
        MappedWindow map;
    };
    struct Line {
        InterruptLine line;
        UioInterrupt irq;
    };
    Window& window_for(std::uint64_t address, std::size_t length);
    std::vector<Window> windows_;
    std::vector<Line> lines_;
};

}  // namespace orbvp::sw
