#include "platform/soc/arm_core.hpp"

#include <cstring>
#include <stdexcept>

#include "tlm/payload.hpp"
#include "tlm/process_guard.hpp"

namespace orbvp {

ArmCore::ArmCore(sc_core::sc_module_name name, IrqLine& orb_irq, IrqLine& camera_irq, bool use_dmi, double clock_hz,
                 TimingStyle style)
    : sc_core::sc_module(name),
      master("bus", style),
      bus(master.socket),
      l2("l2"),
      orb_irq_(orb_irq),
      camera_irq_(camera_irq),
      use_dmi_(use_dmi),
      cpu_period_(sc_core::sc_time(1.0 / clock_hz, sc_core::SC_SEC)) {
    master.on_invalidate([this](sc_dt::uint64 start, sc_dt::uint64 end) {
        if (dmi_valid_ && start <= dmi_.get_end_address() && end >= dmi_.get_start_address()) dmi_valid_ = false;
    });
    SC_THREAD(run);
}

bool ArmCore::dmi_read(std::uint64_t address, void* data, std::size_t length) {
    if (!use_dmi_) return false;
    auto covers = [&] {
        return dmi_valid_ && dmi_.is_read_allowed() && address >= dmi_.get_start_address() &&
               address + length - 1 <= dmi_.get_end_address();
    };
    if (!covers()) {
        tlm::tlm_generic_payload gp;
        prepare_payload(gp, tlm::TLM_READ_COMMAND, address, nullptr, 0);
        dmi_.init();
        dmi_valid_ = bus->get_direct_mem_ptr(gp, dmi_);
        if (!covers()) return false;
    }
    std::memcpy(data, dmi_.get_dmi_ptr() + (address - dmi_.get_start_address()), length);
    qk_.inc(dmi_.get_read_latency() * double(length));  // the time the copy would take
    if (qk_.need_sync()) qk_.sync();
    dmi_bytes_ += length;
    return true;
}

bool ArmCore::l2_read(std::uint64_t address, void* data, std::size_t length) {
    if (length == 0) return false;
    if (use_dmi_) {
        auto covers = [&] {
            return l2_dmi_valid_ && address >= l2_dmi_.get_start_address() &&
                   address + length - 1 <= l2_dmi_.get_end_address();
        };
        if (!covers()) {
            tlm::tlm_generic_payload gp;
            prepare_payload(gp, tlm::TLM_READ_COMMAND, address, nullptr, 0);
            l2_dmi_.init();
            l2_dmi_valid_ = l2->get_direct_mem_ptr(gp, l2_dmi_);
            if (!covers()) return false;
        }
        std::memcpy(data, l2_dmi_.get_dmi_ptr() + (address - l2_dmi_.get_start_address()), length);
        qk_.inc(l2_dmi_.get_read_latency() * double(length));
        if (l2_dmi_read_) l2_dmi_read_(length);
    } else {
        tlm::tlm_generic_payload gp;
        prepare_payload(gp, tlm::TLM_READ_COMMAND, address, data, unsigned(length));
        sc_core::sc_time d = qk_.get_local_time();
        l2->b_transport(gp, d);
        if (!gp.is_response_ok()) return false;
        qk_.set(d);
    }
    if (qk_.need_sync()) qk_.sync();
    l2_bytes_ += length;
    return true;
}

void ArmCore::run() {
    ProcessGuard::run(name(), [this] {
        qk_.reset();
        if (task_) task_(*this);
        qk_.sync();
        finished_ = true;
    });
}

tlm::tlm_response_status ArmCore::transfer(tlm::tlm_command cmd, std::uint64_t address, void* data, unsigned length) {
    tlm::tlm_generic_payload gp;
    prepare_payload(gp, cmd, address, data, length);
    if (master.style() == TimingStyle::ApproximatelyTimed) qk_.sync();  // phases happen in SystemC time
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    const sc_core::sc_time done = master.transport(gp, now + qk_.get_local_time());
    qk_.set(done > sc_core::sc_time_stamp() ? done - sc_core::sc_time_stamp() : sc_core::SC_ZERO_TIME);
    if (qk_.need_sync()) qk_.sync();
    if (!gp.is_response_ok()) ++bus_errors_;
    return gp.get_response_status();
}

std::uint32_t ArmCore::read32(std::uint64_t address) {
    std::uint32_t v = 0;
    if (transfer(tlm::TLM_READ_COMMAND, address, &v, 4) != tlm::TLM_OK_RESPONSE)
        throw std::runtime_error(std::string(name()) + ": bus error reading " + std::to_string(address));
    return v;
}

void ArmCore::write32(std::uint64_t address, std::uint32_t value) {
    qk_.sync();  // a register write is where the core meets the hardware: be on time
    if (transfer(tlm::TLM_WRITE_COMMAND, address, &value, 4) != tlm::TLM_OK_RESPONSE)
        throw std::runtime_error(std::string(name()) + ": bus error writing " + std::to_string(address));
    qk_.sync();
}

void ArmCore::read_block(std::uint64_t address, void* data, std::size_t length) {
    if (l2_read(address, data, length) || dmi_read(address, data, length)) return;
    // memcpy-like copy in 4 KiB transactions (a cache-line refill stream on the real core).
    auto* p = static_cast<std::uint8_t*>(data);
    for (std::size_t done = 0; done < length;) {
        const unsigned n = unsigned(std::min<std::size_t>(4096, length - done));
        if (transfer(tlm::TLM_READ_COMMAND, address + done, p + done, n) != tlm::TLM_OK_RESPONSE)
            throw std::runtime_error(std::string(name()) + ": bus error reading a block at " + std::to_string(address));
        done += n;
    }
}

bool ArmCore::wait_for_interrupt(sw::InterruptLine line, double timeout_s) {
    qk_.sync();
    IrqLine& irq = line == sw::IRQ_ORB ? orb_irq_ : camera_irq_;
    if (timeout_s == kForever) {
        irq.wait_raised();
        return true;
    }
    return irq.wait_raised(sc_core::sc_time(timeout_s, sc_core::SC_SEC));
}

void ArmCore::compute(std::uint64_t cpu_cycles) {
    qk_.inc(cpu_period_ * double(cpu_cycles));
    if (qk_.need_sync()) qk_.sync();
}

bool ArmCore::direct_memory(std::uint64_t address, tlm::tlm_dmi& dmi) {
    if (!use_dmi_) return false;
    tlm::tlm_generic_payload gp;
    prepare_payload(gp, tlm::TLM_READ_COMMAND, address, nullptr, 0);
    dmi.init();
    return bus->get_direct_mem_ptr(gp, dmi) && dmi.is_read_write_allowed();
}

bool ArmCore::irq_level(sw::InterruptLine line) const { return (line == sw::IRQ_ORB ? orb_irq_ : camera_irq_).level(); }

void ArmCore::wait_for_any(std::uint32_t lines, double timeout_s) {
    qk_.sync();
    auto high = [&] {
        return ((lines >> sw::IRQ_ORB) & 1 && orb_irq_.level()) ||
               ((lines >> sw::IRQ_CAMERA) & 1 && camera_irq_.level());
    };
    if (high()) return;
    sc_core::sc_event_or_list edges;
    if ((lines >> sw::IRQ_ORB) & 1) edges |= orb_irq_.posedge_event();
    if ((lines >> sw::IRQ_CAMERA) & 1) edges |= camera_irq_.posedge_event();
    const bool timed = timeout_s != kForever;
    const sc_core::sc_time until = sc_core::sc_time_stamp() + sc_core::sc_time(timed ? timeout_s : 0, sc_core::SC_SEC);
    while (!high()) {
        if (timed && sc_core::sc_time_stamp() >= until) return;
        if (!timed) sc_core::wait(edges);
        else if (edges.size() == 0) sc_core::wait(until - sc_core::sc_time_stamp());
        else sc_core::wait(until - sc_core::sc_time_stamp(), edges);
    }
}

double ArmCore::now_seconds() { return (sc_core::sc_time_stamp() + qk_.get_local_time()).to_seconds(); }

}  // namespace orbvp
