#include "modules/feature_detection/rtl/moments_rtl.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tlm/config/param_set.hpp"

namespace orbvp {
namespace {

// A unit that holds a window this long is broken, not slow: stop instead of hanging.
constexpr std::uint64_t kMaxLatency = 4096;

}  // namespace

void MomentsRtl::require(int cycles_per_feature) {
    if (moments_rtl_points().empty())
        throw ParamError(
            "moments.impl = rtl: this build has no Verilated RTL; install Debian's package 'verilator' and "
            "configure with -DORBVP_RTL=ON, or use moments.impl = model");
    std::string built;
    for (int c : moments_rtl_points()) {
        if (c == cycles_per_feature) return;
        built += (built.empty() ? "" : ", ") + std::to_string(c);
    }
    throw ParamError(
        "moments.impl = rtl: no Verilated unit for moments.cycles_per_feature = " + std::to_string(cycles_per_feature) +
        " (this build has " + built + "; add it to -DORBVP_RTL_MOMENTS_CYCLES_PER_FEATURE)");
}

MomentsRtl::MomentsRtl(int cycles_per_feature) {
    require(cycles_per_feature);
    pins_ = make_moments_pins(cycles_per_feature);
    pins_->set_valid(false);
    pins_->set_reset(true);
    tick();
    pins_->set_reset(false);
}

Moments MomentsRtl::compute(const std::uint8_t* centre, int stride, std::uint64_t& latency_cycles) {
    if (!pins_->in_ready()) throw std::logic_error("moments RTL: the unit is busy after its last result");
    pins_->load_window(centre, stride);
    pins_->set_valid(true);
    tick();
    pins_->set_valid(false);
    latency_cycles = 1;
    while (!pins_->out_valid()) {
        if (latency_cycles >= kMaxLatency) throw std::logic_error("moments RTL: no result after 4096 clocks");
        tick();
        ++latency_cycles;
    }
    return pins_->result();
}

std::vector<Moments> MomentsRtl::stream(const std::vector<const std::uint8_t*>& centres, int stride,
                                        MomentsRtlTiming& timing) {
    std::vector<Moments> out;
    out.reserve(centres.size());
    timing = {};
    std::uint64_t cycle = 0, last_out = 0;
    std::size_t next = 0;
    while (out.size() < centres.size()) {
        // RB1 takes the next window only when the unit has read the last one's final slice.
        const bool offered = next < centres.size() && pins_->in_ready();
        if (offered) pins_->load_window(centres[next], stride);
        pins_->set_valid(offered);
        tick();
        ++cycle;
        if (offered) ++next;
        if (cycle > (centres.size() + 1) * kMaxLatency) throw std::logic_error("moments RTL: stream stalled");
        if (!pins_->out_valid()) continue;
        if (out.empty()) timing.latency_cycles = cycle;
        else timing.initiation_interval = std::max(timing.initiation_interval, cycle - last_out);
        last_out = cycle;
        out.push_back(pins_->result());
    }
    timing.total_cycles = cycle;
    pins_->set_valid(false);
    return out;
}

}  // namespace orbvp
