#include "modules/orientation/orientation_module.hpp"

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
        rtl_ = std::make_unique<OrientationRtl>(cfg.orb.orientation.word_length, cfg.orb.orientation.frac_bits);
}

void OrientationModule::execute(BlockCommand& c) {
    if (c.op != BlockOp::Orient) {
        c.error = true;
        return;
    }
    std::uint8_t entry[kCornerEntryBytes];
    access(ram3, tlm::TLM_READ_COMMAND, std::uint64_t(c.index) * kCornerEntryBytes, entry, sizeof entry, c);
    const CornerEntry corner = decode_corner(entry);
    std::uint64_t latency = std::uint64_t(cfg_.orientation.latency_cycles);
    // With the RTL, the result and its latency are what the Verilated unit gives.
    const SinCos sc = rtl_ ? rtl_->compute(corner.m10, corner.m01, latency)
                           : orientation(corner.m10, corner.m01, cfg_.orb.orientation);
    std::int32_t out[2] = {sc.sin_q, sc.cos_q};
    access(ram2, tlm::TLM_WRITE_COMMAND, std::uint64_t(c.index) * AccelConfig::kRam2EntryBytes, out, sizeof out, c,
           period_ * double(latency));
    activity_.add(ev_features_);
    activity_.add(ev_multiplies_, 2);
    activity_.add(ev_divides_, 2);
    activity_.add(ev_sqrts_);
    c.cycles = 1;  // pipelined: a new feature every cycle, so it never stalls detection
    c.bound_by = "orientation";
}

}  // namespace orbvp
