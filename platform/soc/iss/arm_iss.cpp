#include "platform/soc/iss/arm_iss.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "platform/soc/arm_core.hpp"
#include "platform/soc/iss/unicorn_api.hpp"

namespace orbvp {

namespace {

constexpr std::uint32_t kCpsrI = 1u << 7, kCpsrA = 1u << 8, kCpsrT = 1u << 5, kModeMask = 0x1F, kModeIrq = 0x12;
constexpr std::uint32_t kIrqVector = 0x18;
constexpr int kConsoleLinesInErrors = 5;

double host_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Adds the host time of its scope to `sum`.
struct HostTimer {
    double& sum;
    double start = host_seconds();
    ~HostTimer() { sum += host_seconds() - start; }
};

std::string hex(std::uint64_t v) {
    char b[24];
    std::snprintf(b, sizeof b, "0x%08llx", static_cast<unsigned long long>(v));
    return b;
}

const UnicornApi& uc() { return UnicornApi::get(); }

void check(uc_err e, const char* what) {
    if (e != UC_ERR_OK) throw IssFault(std::string("unicorn: ") + what + ": " + uc().strerror(e));
}

std::uint32_t reg(uc_engine* engine, int r) {
    std::uint32_t v = 0;
    uc().reg_read(engine, r, &v);
    return v;
}

}  // namespace

struct ArmIss::Region {
    ArmIss* iss;
    std::uint64_t base;
    ArmIss::Window window;
};

namespace {
std::uint64_t read_cb(uc_engine*, std::uint64_t offset, unsigned size, void* user) {
    auto* r = static_cast<ArmIss::Region*>(user);
    return r->iss->on_read(r->base + offset, size, r->window);
}
void write_cb(uc_engine*, std::uint64_t offset, unsigned size, std::uint64_t value, void* user) {
    auto* r = static_cast<ArmIss::Region*>(user);
    r->iss->on_write(r->base + offset, size, value, r->window);
}
void block_cb(uc_engine*, std::uint64_t address, std::uint32_t size, void* user) {
    static_cast<ArmIss*>(user)->on_block(address, size);
}
bool unmapped_cb(uc_engine*, uc_mem_type type, std::uint64_t address, int, std::int64_t, void* user) {
    static_cast<ArmIss*>(user)->on_unmapped(int(type), address);
    return false;
}
}  // namespace

ArmIss::ArmIss(ArmCore& core, CorePort& port, const IssConfig& cfg)
    : core_(core), port_(port), cfg_(cfg), ram_(cfg.ram_bytes, 0) {
    check(uc().open(UC_ARCH_ARM, UC_MODE_ARM, &uc_), "open");
    check(uc().ctl(uc_, UC_CTL_WRITE(UC_CTL_CPU_MODEL, 1), UC_CPU_ARM_CORTEX_A9), "Cortex-A9");
    check(uc().mem_map_ptr(uc_, port::RAM_BASE, ram_.size(), UC_PROT_ALL, ram_.data()), "local RAM");
    map_window(port::BASE, port::SIZE, Window::Port);
    uc_hook h;
    check(uc().hook_add(uc_, &h, UC_HOOK_BLOCK, reinterpret_cast<void*>(block_cb), this, 1, 0), "block hook");
    check(uc().hook_add(uc_, &h, UC_HOOK_MEM_UNMAPPED, reinterpret_cast<void*>(unmapped_cb), this, 1, 0),
          "unmapped "
          "hook");
    check(uc().ctl(uc_, UC_CTL_WRITE(UC_CTL_UC_USE_EXITS, 1), 1),
          "exits");  // no exit address: only WFI, EXIT and faults end a slice
    // A slice is one global quantum of the core's time.
    const double quantum_s = tlm_utils::tlm_quantumkeeper::get_global_quantum().to_seconds();
    slice_ = std::max<std::uint64_t>(1, std::uint64_t(quantum_s * cfg_.clock_hz / cfg_.cpi));
}

ArmIss::~ArmIss() {
    if (uc_) uc().close(uc_);
}

void ArmIss::load(const ElfImage& image) {
    for (const ElfSegment& s : image.segments()) {
        if (std::uint64_t(s.address) + s.memory_bytes > port::RAM_BASE + ram_.size() || s.address < port::RAM_BASE)
            throw IssFault(image.path() + ": a segment at " + hex(s.address) + " (" + std::to_string(s.memory_bytes) +
                           " bytes) lies outside the core's local RAM (" + hex(port::RAM_BASE) + ", " +
                           std::to_string(ram_.size()) + " bytes)");
        std::memcpy(&ram_[s.address - port::RAM_BASE], s.bytes.data(), s.bytes.size());
    }
    entry_ = image.entry();
}

void ArmIss::map_window(std::uint64_t base, std::uint64_t size, Window window) {
    regions_.push_back(std::make_unique<Region>(Region{this, base, window}));
    check(uc().mmio_map(uc_, base, size, read_cb, regions_.back().get(), write_cb, regions_.back().get()),
          ("window at " + hex(base)).c_str());
}

void ArmIss::map_device(std::uint64_t base, std::uint64_t size) { map_window(base, size, Window::Device); }

void ArmIss::map_memory(std::uint64_t base, std::uint64_t size, bool dmi_allowed) {
    if (size == 0) return;
    tlm::tlm_dmi dmi;
    if (dmi_allowed && core_.direct_memory(base, dmi) && dmi.get_start_address() <= base &&
        dmi.get_end_address() >= base + size - 1) {
        check(uc().mem_map_ptr(uc_, base, size, UC_PROT_ALL, dmi.get_dmi_ptr() + (base - dmi.get_start_address())),
              "DMI memory");
        dmi_mapped_ = true;
        return;
    }
    map_window(base, size, Window::Memory);
}

void ArmIss::read_ram(std::uint32_t address, void* data, std::size_t length) const {
    if (address < port::RAM_BASE || std::uint64_t(address) - port::RAM_BASE + length > ram_.size())
        throw IssFault("the firmware reported a buffer at " + hex(address) + " outside its local RAM");
    std::memcpy(data, &ram_[address - port::RAM_BASE], length);
}

std::uint32_t ArmIss::block_instructions(std::uint64_t address, std::uint32_t size) {
    const std::uint64_t key = address << 16 | size;
    BlockCount& slot = block_counts_[(address >> 1) & (kBlockCache - 1)];
    if (slot.key == key) return slot.instructions;
    std::uint32_t n = size / 4;
    if (reg(uc_, UC_ARM_REG_CPSR) & kCpsrT) {  // Thumb-2: 16-bit, or 32-bit when the first halfword says so
        std::vector<std::uint16_t> half(size / 2);
        uc().mem_read(uc_, address, half.data(), half.size() * 2);
        n = 0;
        for (std::size_t i = 0; i < half.size(); ++i, ++n)
            if ((half[i] >> 11) >= 0x1D) ++i;
    }
    slot = {key, n};
    return n;
}

void ArmIss::on_block(std::uint64_t address, std::uint32_t size) {
    if (irq_pending_ && !(reg(uc_, UC_ARM_REG_CPSR) & kCpsrI)) {
        enter_irq(std::uint32_t(address));  // the block has not run: it is where the handler returns
        return;
    }
    executed_ += block_instructions(address, size);
    if (cfg_.runaway_instructions && executed_ - progress_ > cfg_.runaway_instructions)
        stop("a runaway loop: " + std::to_string(executed_ - progress_) +
             " instructions without a device access, a port access or a WFI that slept (cpu.runaway_instructions)");
    else if (executed_ >= slice_end_) {
        stopped_ = true;
        uc().emu_stop(uc_);
    }
}

void ArmIss::enter_irq(std::uint32_t return_address) {
    const std::uint32_t cpsr = reg(uc_, UC_ARM_REG_CPSR);
    const std::uint32_t irq = (cpsr & ~(kModeMask | kCpsrT)) | kModeIrq | kCpsrI | kCpsrA;
    const std::uint32_t lr = return_address + 4, pc = kIrqVector;
    uc().reg_write(uc_, UC_ARM_REG_CPSR, &irq);  // switches to the IRQ mode's banked SP and LR
    uc().reg_write(uc_, UC_ARM_REG_SPSR, &cpsr);
    uc().reg_write(uc_, UC_ARM_REG_LR, &lr);
    uc().reg_write(uc_, UC_ARM_REG_PC, &pc);  // Unicorn leaves the current block for the vector
    irq_pending_ = false;                     // until the handler's next access says otherwise
}

void ArmIss::account() {
    const std::uint64_t cycles = std::uint64_t(double(executed_) * cfg_.cpi);
    core_.compute(cycles - cycles_done_);
    cycles_done_ = cycles;
}

std::uint32_t ArmIss::soc_levels() const {
    return std::uint32_t(core_.irq_level(sw::IRQ_ORB)) << port::IRQ_ORB | std::uint32_t(core_.irq_level(sw::IRQ_CAMERA))
                                                                              << port::IRQ_CAMERA;
}

std::uint64_t ArmIss::now_ps() const { return std::uint64_t(std::llround(core_.now_seconds() * 1e12)); }

void ArmIss::refresh_pending() { irq_pending_ = port_.pending(soc_levels()) != 0; }

void ArmIss::stop(const std::string& fault, std::optional<std::uint64_t> address) {
    if (fault_.empty()) {
        fault_ = fault;
        fault_address_ = address.value_or(0);
        fault_has_address_ = address.has_value();
    }
    stopped_ = true;
    uc().emu_stop(uc_);
}

std::uint64_t ArmIss::on_read(std::uint64_t address, unsigned size, Window window) {
    const HostTimer timer{callback_s_};
    progress_ = executed_;
    account();
    std::uint64_t value = 0;
    if (window == Window::Port) {
        std::uint32_t v = 0;
        const std::uint32_t offset = std::uint32_t(address - port::BASE);
        if (size != 4) stop("a " + std::to_string(size) + "-byte read of the core port (32-bit only)", address);
        else if (offset == port::IRQ_STATUS) v = port_.pending(soc_levels());
        else if (!port_.read(offset, v)) stop("a read of an undecoded core-port register", address);
        value = v;
    } else {
        try {
            if (window == Window::Memory) core_.read_block(address, &value, size);
            else if (size == 4) value = core_.read32(address);
            else stop("a " + std::to_string(size) + "-byte read of a device (32-bit registers only)", address);
        } catch (const std::exception& e) {
            stop(std::string("a bus error response: ") + e.what(), address);
        }
    }
    refresh_pending();
    return value;
}

void ArmIss::on_write(std::uint64_t address, unsigned size, std::uint64_t value, Window window) {
    const HostTimer timer{callback_s_};
    progress_ = executed_;
    account();
    if (size != 4) {
        stop("a " + std::to_string(size) + "-byte write outside local RAM (32-bit writes only)", address);
        return;
    }
    if (window == Window::Port) {
        if (!port_.write(std::uint32_t(address - port::BASE), std::uint32_t(value), *on_report_))
            stop("a write to an undecoded core-port register", address);
        if (port_.exited()) {
            stopped_ = true;
            uc().emu_stop(uc_);
        }
    } else {
        try {
            core_.write32(address, std::uint32_t(value));
        } catch (const std::exception& e) {
            stop(std::string("a bus error response: ") + e.what(), address);
        }
    }
    refresh_pending();
}

void ArmIss::on_unmapped(int type, std::uint64_t address) {
    if (!fault_.empty()) return;
    fault_ = type == UC_MEM_FETCH_UNMAPPED   ? "a prefetch abort (an instruction fetch outside every mapped region)"
             : type == UC_MEM_WRITE_UNMAPPED ? "a data abort (a write outside every mapped region)"
                                             : "a data abort (a read outside every mapped region)";
    fault_address_ = address;
    fault_has_address_ = true;
}

void ArmIss::fail(const std::string& what, std::uint32_t pc, std::uint64_t address, bool has_address) {
    std::string m = "cpu0 (ISS): " + what + " at pc " + hex(pc);
    if (has_address) m += ", address " + hex(address);
    m += ", after " + std::to_string(executed_) + " instructions";
    const std::string tail = port_.console_tail(kConsoleLinesInErrors);
    m += tail.empty() ? "; the console is empty" : "; the console's last lines:\n" + tail;
    throw IssFault(m);
}

void ArmIss::sleep_in_wfi(std::uint32_t pc) {
    std::uint32_t lines = port_.enabled() & ((1u << port::IRQ_ORB) | (1u << port::IRQ_CAMERA));
    const bool timer = port_.timer_armed() && (port_.enabled() >> port::IRQ_TIMER & 1);
    if (port_.pending(soc_levels())) return;  // no sleep: a WFI loop on a masked line is no progress
    progress_ = executed_;
    if (!lines && !timer) fail("WFI with every interrupt disabled (the core would sleep forever)", pc, 0, false);
    double timeout_s = sw::BusIo::kForever;
    if (timer) {
        const std::uint64_t now = now_ps(), at = port_.timer_at_ps();
        timeout_s = at > now ? double(at - now) * 1e-12 : 0.0;
    }
    core_.wait_for_any(lines, timeout_s);
}

void ArmIss::run(const std::function<void(std::uint32_t)>& on_report) {
    on_report_ = &on_report;
    std::uint32_t pc = entry_;
    bool thumb = pc & 1;
    while (!port_.exited()) {
        refresh_pending();
        slice_end_ = executed_ + slice_;
        stopped_ = false;
        const double start = host_seconds(), callbacks = callback_s_;
        const uc_err e = uc().emu_start(uc_, pc | (thumb ? 1 : 0), 0, 0, 0);
        emulation_s_ += host_seconds() - start - (callback_s_ - callbacks);
        pc = reg(uc_, UC_ARM_REG_PC);
        thumb = reg(uc_, UC_ARM_REG_CPSR) & kCpsrT;
        account();
        if (!fault_.empty()) fail(fault_, pc, fault_address_, fault_has_address_);
        switch (e) {
        case UC_ERR_OK: break;
        case UC_ERR_INSN_INVALID: fail("an undefined instruction", pc, 0, false);
        case UC_ERR_EXCEPTION: fail("an exception the platform does not model (SVC, BKPT)", pc, 0, false);
        default: fail(std::string("an access Unicorn refused (") + uc().strerror(e) + ")", pc, 0, false);
        }
        if (!stopped_) sleep_in_wfi(pc);  // uc_emu_start returns by itself only at WFI
    }
    on_report_ = nullptr;
}

}  // namespace orbvp
