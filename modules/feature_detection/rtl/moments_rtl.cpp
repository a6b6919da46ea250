#include "modules/feature_detection/rtl/moments_rtl.hpp"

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

template <class Read>
RtlStreamTiming MomentsRtl::run(const std::uint8_t* const* centres, std::size_t n, int stride, std::uint64_t max_cycles,
                                const char* stalled, Read&& read) {
    // RB1 takes the next window only when the unit has read the last one's final slice.
    return clock_stream(
        *pins_, n, n, max_cycles, stalled,
        [&](std::size_t i) {
            const bool taken = i < n && pins_->in_ready();
            if (taken) pins_->load_window(centres[i], stride);
            pins_->set_valid(taken);
            return taken;
        },
        read);
}

Moments MomentsRtl::compute(const std::uint8_t* centre, int stride, std::uint64_t& latency_cycles) {
    if (!pins_->in_ready()) throw std::logic_error("moments RTL: the unit is busy after its last result");
    Moments m;
    latency_cycles = run(&centre, 1, stride, kMaxLatency, "moments RTL: no result after 4096 clocks", [&](std::size_t) {
                         m = pins_->result();
                     }).latency_cycles;
    return m;
}

std::vector<Moments> MomentsRtl::stream(const std::vector<const std::uint8_t*>& centres, int stride,
                                        RtlStreamTiming& timing) {
    std::vector<Moments> out;
    out.reserve(centres.size());
    timing = run(centres.data(), centres.size(), stride, (centres.size() + 1) * kMaxLatency,
                 "moments RTL: stream stalled", [&](std::size_t) { out.push_back(pins_->result()); });
    return out;
}

}  // namespace orbvp
