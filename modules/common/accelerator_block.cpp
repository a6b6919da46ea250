#include "modules/common/accelerator_block.hpp"

#include "tlm/clock.hpp"
#include "tlm/payload.hpp"

namespace orbvp {

AcceleratorBlock::AcceleratorBlock(sc_core::sc_module_name name, const AccelConfig& cfg)
    : sc_core::sc_module(name), cmd("cmd"), cfg_(cfg), period_(sc_core::sc_time(1.0 / cfg.clock_hz, sc_core::SC_SEC)) {
    cmd.register_b_transport(this, &AcceleratorBlock::b_transport);
}

std::uint64_t AcceleratorBlock::cycles_of(const sc_core::sc_time& t) const { return to_cycles(t, period_); }

std::uint64_t AcceleratorBlock::stall_cycles() const {
    std::uint64_t n = 0;
    for (const auto& e : stalls_.entries()) n += e.count;
    return n;
}

std::uint64_t AcceleratorBlock::bounded(std::uint64_t work, std::uint64_t mem, std::size_t mem_cause) {
    if (mem <= work) {
        ++work_bound_steps_;
        return work;
    }
    ++mem_bound_steps_;
    stalls_.add(mem_cause, mem - work);
    return mem;
}

sc_core::sc_time AcceleratorBlock::local_from(const sc_core::sc_time& at) const {
    const sc_core::sc_time due = command_start_ + at, now = sc_core::sc_time_stamp();
    return due > now ? due - now : sc_core::SC_ZERO_TIME;
}

std::uint64_t AcceleratorBlock::access(tlm::tlm_fw_transport_if<>& target, DmiCache& dmi, tlm::tlm_command command,
                                       std::uint64_t address, void* data, unsigned length, BlockCommand& c,
                                       const sc_core::sc_time& at) {
    // `at` is an offset from the command's start. A loosely-timed target returns at once with
    // the delay annotated; an approximately-timed bus may wait() inside, moving SystemC time on
    // and handing back only what is left. Measuring on absolute times serves both.
    // A target that answers without waiting costs what it added to the delay, even when `at`
    // lies behind SystemC time (another access of the command waited meanwhile).
    // SystemC time read once before the call: sc_time_stamp() is a library call on the per-access path.
    const sc_core::sc_time due = command_start_ + at, before = sc_core::sc_time_stamp();
    const sc_core::sc_time d_in = due > before ? due - before : sc_core::SC_ZERO_TIME;
    sc_core::sc_time d = d_in;
    // Loosely timed, the access goes through the target's DMI grant where it gave one: the taps
    // on the way add the same cycles and counts as the transaction would, and nothing waits.
    if (cfg_.dmi && dmi.access(target, command, address, data, length, d)) return cycles_of(d - d_in);
    tlm::tlm_generic_payload& gp = payload_;  // reused: a payload's construction allocates
    prepare_payload(gp, command, address, data, length);
    target.b_transport(gp, d);
    if (!gp.is_response_ok()) c.error = true;
    if (sc_core::sc_time_stamp() == before) return d > d_in ? cycles_of(d - d_in) : 0;
    const sc_core::sc_time done = sc_core::sc_time_stamp() + d;
    return done > due ? cycles_of(done - due) : 0;
}

void AcceleratorBlock::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    BlockCommand* c = gp.get_extension<BlockCommand>();
    if (!c) {
        gp.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
        return;
    }
    c->cycles = 0;
    for (const BlockCommand::Held& h : c->held)
        if (h.cause && h.cycles) stalls_.add(h.cause, h.cycles);
    work_bound_steps_ = mem_bound_steps_ = 0;
    command_start_ = sc_core::sc_time_stamp() + delay;
    const sc_core::sc_time start = command_start_;  // execute() may start nested commands
    if (c->op != BlockOp::EndLevel) execute(*c);
    busy_cycles_ += c->cycles;
    // The delay handed back is relative to SystemC time now, which an AT bus may have moved.
    const sc_core::sc_time end = start + period_ * double(c->cycles), now = sc_core::sc_time_stamp();
    delay = end > now ? end - now : sc_core::SC_ZERO_TIME;
    if (observer_) observer_(*c, start, end);
    gp.set_response_status(c->error ? tlm::TLM_GENERIC_ERROR_RESPONSE : tlm::TLM_OK_RESPONSE);
}

}  // namespace orbvp
