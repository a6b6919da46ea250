// cpu0 as an instruction-set simulator: a Cortex-A9 (ARMv7-A, VFPv3/NEON) in Unicorn 2 running
// a firmware ELF from the core's local RAM. Outside that RAM, its loads and stores go out as
// the core's bus transactions (ArmCore: TLM through the AXI interconnect, with its quantum
// keeper): device windows through Unicorn's MMIO callbacks, DDR as a DMI pointer mapped into
// Unicorn (the fast path) or, without a grant, as MMIO too. The core port (CorePort) is
// served directly.
//
// Time: the instructions executed, counted per translated block by a block hook (one
// callback per block, none per instruction, so blocks run as QEMU's translated code; a count
// limit through uc_emu_start would add a per-instruction hook) x cpu.cpi cycles, plus the bus
// latencies of the transactions, run ahead of SystemC time by at most the global quantum.
//
// Interrupts: Unicorn has no interrupt input, so the ISS enters the IRQ exception itself as
// ARMv7-A defines it (B1.8.3), at the start of a translated block when a line is pending and
// CPSR.I is clear: SPSR_irq = CPSR, mode IRQ (banked SP, LR), CPSR.I and A set, ARM state,
// LR_irq = the interrupted instruction + 4, PC = VBAR (0) + 0x18. WFI ends uc_emu_start; the
// core then sleeps in SystemC time until an enabled line is pending.
//
// Faults end the run with an IssFault naming the PC, the address and the console's last
// lines: an undefined instruction, a data or prefetch abort (an access outside every mapped
// region), a bus error response, and a runaway loop (cpu.runaway_instructions executed
// without a device access, a port access or WFI).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "platform/soc/iss/core_port.hpp"
#include "platform/soc/iss/elf_image.hpp"

struct uc_struct;

namespace orbvp {

class ArmCore;

struct IssConfig {
    double cpi = 1.5;                        // cpu.cpi
    double clock_hz = 2.26e9;                // cpu.clock_hz
    std::uint64_t runaway_instructions = 0;  // cpu.runaway_instructions
    std::uint32_t ram_bytes = 16u << 20;     // local RAM at port::RAM_BASE (firmware.ld's __ram_size)
};

class IssFault : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ArmIss {
public:
    ArmIss(ArmCore& core, CorePort& port, const IssConfig& cfg);
    ~ArmIss();
    ArmIss(const ArmIss&) = delete;
    ArmIss& operator=(const ArmIss&) = delete;

    // Copies the image's segments into local RAM; throws IssFault if one lies outside it.
    void load(const ElfImage& image);
    // Registers: every access is a 32-bit bus transaction of the core.
    void map_device(std::uint64_t base, std::uint64_t size);
    // Memory: a DMI pointer when the target grants one (and `dmi`), else each access is one of
    // the core's reads (ArmCore::read_block: its L2 first, then the bus) or 32-bit writes.
    void map_memory(std::uint64_t base, std::uint64_t size, bool dmi = true);

    // Runs from the image's entry until the firmware writes the port's EXIT; throws IssFault.
    // `on_report` gets the local-RAM address of each REPORT.
    void run(const std::function<void(std::uint32_t)>& on_report);

    std::uint64_t instructions() const { return executed_; }
    // Host seconds spent executing instructions: inside uc_emu_start, less the callbacks to
    // devices and the port (and the SystemC time they wait). The ISS's own speed is
    // instructions() / emulation_seconds().
    double emulation_seconds() const { return emulation_s_; }
    bool dmi_mapped() const { return dmi_mapped_; }
    // Local RAM as the firmware left it (reports point into it).
    void read_ram(std::uint32_t address, void* data, std::size_t length) const;

    // Unicorn's callbacks (public for the C trampolines in arm_iss.cpp).
    void on_block(std::uint64_t address, std::uint32_t size);
    enum class Window { Port, Device, Memory };
    std::uint64_t on_read(std::uint64_t address, unsigned size, Window window);
    void on_write(std::uint64_t address, unsigned size, std::uint64_t value, Window window);
    void on_unmapped(int type, std::uint64_t address);

    struct Region;  // a mapped window, the callbacks' user data
    void map_window(std::uint64_t base, std::uint64_t size, Window window);

private:
    std::uint32_t block_instructions(std::uint64_t address, std::uint32_t size);
    void account();  // turns the instructions executed since the last call into core time
    void refresh_pending();
    void enter_irq(std::uint32_t return_address);
    void sleep_in_wfi(std::uint32_t pc);
    [[noreturn]] void fail(const std::string& what, std::uint32_t pc, std::uint64_t address, bool has_address);
    // From a callback: ends the slice with a fault (at `address`, for an access).
    void stop(const std::string& fault, std::optional<std::uint64_t> address = std::nullopt);
    std::uint32_t soc_levels() const;
    std::uint64_t now_ps() const;

    ArmCore& core_;
    CorePort& port_;
    IssConfig cfg_;
    uc_struct* uc_ = nullptr;
    std::vector<std::uint8_t> ram_;
    std::uint32_t entry_ = 0;
    std::vector<std::unique_ptr<Region>> regions_;
    // Instructions of a translated block, by address and size: a direct-mapped cache (Thumb
    // blocks need decoding, and a hash map would cost more than the block hook itself).
    struct BlockCount {
        std::uint64_t key = ~0ull;
        std::uint32_t instructions = 0;
    };
    static constexpr std::size_t kBlockCache = 4096;
    std::vector<BlockCount> block_counts_ = std::vector<BlockCount>(kBlockCache);
    std::uint64_t executed_ = 0, cycles_done_ = 0, accounted_ = 0, progress_ = 0, slice_end_ = 0, slice_ = 1;
    bool irq_pending_ = false, stopped_ = false, dmi_mapped_ = false;
    std::string fault_;
    std::uint64_t fault_address_ = 0;
    bool fault_has_address_ = false;
    double emulation_s_ = 0, callback_s_ = 0;
    const std::function<void(std::uint32_t)>* on_report_ = nullptr;
};

}  // namespace orbvp
