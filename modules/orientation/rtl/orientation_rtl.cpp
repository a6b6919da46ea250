#include "modules/orientation/rtl/orientation_rtl.hpp"

#include <stdexcept>
#include <string>

#include "tlm/config/param_set.hpp"

namespace orbvp {
namespace {

// A pipeline that holds a feature this long is broken, not slow: stop instead of hanging.
constexpr std::uint64_t kMaxLatency = 4096;

std::string built_points_text() {
    std::string s;
    for (const auto& p : orientation_rtl_points())
        s += (s.empty() ? "" : ", ") + std::string(orientation_style_name(p.style)) + " " +
             std::to_string(p.word_length) + "/" + std::to_string(p.frac_bits);
    return s;
}

}  // namespace

void OrientationRtl::require(const OrientationRtlPoint& point) {
    if (orientation_rtl_points().empty())
        throw ParamError(
            "orientation.impl = rtl: this build has no Verilated RTL; install Debian's package "
            "'verilator' and configure with -DORBVP_RTL=ON, or use orientation.impl = model");
    for (const auto& p : orientation_rtl_points())
        if (p.style == point.style && p.word_length == point.word_length && p.frac_bits == point.frac_bits) return;
    throw ParamError("orientation.impl = rtl: no Verilated unit for orientation.rtl_style = " +
                     std::string(orientation_style_name(point.style)) +
                     ", orientation.word_length = " + std::to_string(point.word_length) +
                     ", orientation.frac_bits = " + std::to_string(point.frac_bits) +
                     " (this build has style word_length/frac_bits " + built_points_text() +
                     "; add the point to -DORBVP_RTL_ORIENTATION_WORD_LENGTHS or "
                     "-DORBVP_RTL_ORIENTATION_STYLE_WORD_LENGTHS)");
}

OrientationRtl::OrientationRtl(const OrientationRtlPoint& point) {
    require(point);
    pins_ = make_orientation_pins(point);
    pins_->drive(false, 0, 0);
    pins_->set_reset(true);
    tick();
    pins_->set_reset(false);
    clocks_ = 0;
}

void OrientationRtl::tick() {
    pins_->clock();
    ++clocks_;
}

void OrientationRtl::check_range(std::int32_t m) const {
    constexpr std::int32_t lo = -(1 << (kOrientationMomentBits - 1)), hi = (1 << (kOrientationMomentBits - 1)) - 1;
    if (m < lo || m > hi)
        throw std::out_of_range("orientation RTL: moment " + std::to_string(m) + " does not fit the unit's " +
                                std::to_string(kOrientationMomentBits) + "-bit ports");
}

template <class Read>
RtlStreamTiming OrientationRtl::run(const Moments* in, std::size_t n, std::uint64_t max_cycles, const char* stalled,
                                    Read&& read) {
    // A feature is driven until the unit takes it (in_ready at the edge).
    const RtlStreamTiming timing = clock_stream(
        *pins_, n, n, max_cycles, stalled,
        [&](std::size_t i) {
            if (i == n) {
                pins_->drive(false, 0, 0);
                return false;
            }
            const bool taken = pins_->in_ready();
            check_range(in[i].m10);
            check_range(in[i].m01);
            pins_->drive(true, in[i].m10, in[i].m01);
            return taken;
        },
        read);
    clocks_ += timing.total_cycles;
    return timing;
}

SinCos OrientationRtl::compute(std::int32_t m10, std::int32_t m01, std::uint64_t& latency_cycles) {
    check_range(m10);
    check_range(m01);
    if (!pins_->in_ready()) throw std::logic_error("orientation RTL: the unit is busy after its last result");
    const Moments one{m10, m01};
    SinCos sc;
    latency_cycles = run(&one, 1, kMaxLatency, "orientation RTL: no result after 4096 clocks", [&](std::size_t) {
                         sc = pins_->result();
                     }).latency_cycles;
    return sc;
}

std::vector<SinCos> OrientationRtl::stream(const std::vector<Moments>& in, RtlStreamTiming& timing) {
    std::vector<SinCos> out;
    out.reserve(in.size());
    timing = run(in.data(), in.size(), (in.size() + 1) * kMaxLatency, "orientation RTL: stream stalled",
                 [&](std::size_t) { out.push_back(pins_->result()); });
    return out;
}

}  // namespace orbvp
