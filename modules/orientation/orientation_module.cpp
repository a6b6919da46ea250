#include "modules/orientation/orientation_module.hpp"

#include <algorithm>

#include "modules/common/corner_entry.hpp"
#include "modules/orientation/orientation_cost.hpp"
#include "modules/orientation/orientation_kernel.hpp"

namespace orbvp {

HardwareCost OrientationModule::cost() const { return orientation_cost(cfg_); }

OrientationModule::OrientationModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg), ram3("ram3"), ram2("ram2") {
    ev_features_ = activity_.declare("features");
    ev_multiplies_ = activity_.declare("multiplies");
    ev_divides_ = activity_.declare("divides");
    ev_sqrts_ = activity_.declare("square_roots");
    if (cfg.orientation.rtl())
        rtl_ = std::make_unique<OrientationRtl>(OrientationRtlPoint{
            cfg.orientation.rtl_style, cfg.orb.orientation.word_length, cfg.orb.orientation.frac_bits});
    // A pipelined unit takes a feature every clock, as fast as the moments unit can deliver them,
    // so only an iterative one can keep a feature waiting.
    if (cfg.orientation.initiation_interval > 1) stall_busy_ = declare_stall("previous_feature");
}

void OrientationModule::execute(BlockCommand& c) {
    if (c.op != BlockOp::Orient) {
        c.error = true;
        return;
    }
    // An iterative unit takes the feature once it is done with the previous one: the moments
    // wait in RAM3. The stall is the time any feature waited (features queue behind each other:
    // their waits overlap, and are counted once).
    const std::uint64_t interval = std::uint64_t(cfg_.orientation.initiation_interval);
    std::uint64_t wait = 0;
    if (interval > 1) {
        const sc_core::sc_time arrival = command_start(), start = std::max(arrival, free_at_);
        wait = cycles_of(start - arrival);
        const sc_core::sc_time from = std::max(arrival, waited_until_);
        if (start > from) stalls_.add(stall_busy_, cycles_of(start - from));
        waited_until_ = std::max(waited_until_, start);
        free_at_ = start + period_ * double(interval);
    }
    std::uint8_t entry[kCornerEntryBytes];
    access(ram3, tlm::TLM_READ_COMMAND, std::uint64_t(c.index) * kCornerEntryBytes, entry, sizeof entry, c,
           period_ * double(wait));
    const CornerEntry corner = decode_corner(entry);
    std::uint64_t latency = std::uint64_t(cfg_.orientation.latency_cycles);
    // With the RTL, the result and its latency are what the Verilated unit gives.
    const SinCos sc = rtl_ ? rtl_->compute(corner.m10, corner.m01, latency)
                           : orientation(corner.m10, corner.m01, cfg_.orb.orientation);
    std::int32_t out[2] = {sc.sin_q, sc.cos_q};
    access(ram2, tlm::TLM_WRITE_COMMAND, std::uint64_t(c.index) * AccelConfig::kRam2EntryBytes, out, sizeof out, c,
           period_ * double(wait + latency));
    activity_.add(ev_features_);
    activity_.add(ev_multiplies_, 2);
    activity_.add(ev_divides_, 2);
    activity_.add(ev_sqrts_);
    c.cycles = interval;  // busy until it takes the next feature
    c.ready_cycles = wait + latency;
    c.bound_by = "orientation";
}

}  // namespace orbvp
