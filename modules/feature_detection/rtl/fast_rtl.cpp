#include "modules/feature_detection/rtl/fast_rtl.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tlm/config/param_set.hpp"

namespace orbvp {
namespace {

constexpr int kWindowLines = 7;
// A pipeline still busy this long after a line's last column is broken, not slow: stop, don't hang.
constexpr int kMaxDrain = 1024;
// The decision for column x of line y-1 completes with column x + 4 of line y (3 for the ring,
// 1 for the NMS): the reference point of the measured depth.
constexpr int kLookahead = 4;

}  // namespace

void FastRtl::require() {
    if (!make_fast_pins())
        throw ParamError(
            "fast.impl = rtl: this build has no Verilated RTL; install Debian's package 'verilator' "
            "and configure with -DORBVP_RTL=ON, or use fast.impl = model");
}

FastRtl::FastRtl() : pins_(make_fast_pins()) {
    if (!pins_) require();
    pins_->drive({});
    pins_->set_reset(true);
    pins_->clock();
    pins_->set_reset(false);
}

void FastRtl::begin_level(int width, int threshold, int border) {
    if (width < 2 * border + 1 || width > kFastRtlMaxWidth || threshold < 0 || threshold > 255 || border < 4 ||
        border > 127)
        throw std::invalid_argument("FAST RTL: width " + std::to_string(width) + ", threshold " +
                                    std::to_string(threshold) + ", border " + std::to_string(border) +
                                    " outside the unit's range (width <= " + std::to_string(kFastRtlMaxWidth) +
                                    ", border 4..127)");
    width_ = width;
    pins_->configure(width, threshold, border);
}

void FastRtl::tick() {
    pins_->clock();
    ++clocks_;
}

FastInputs FastRtl::column(const std::uint8_t* window, int x, bool score, bool nms) const {
    FastInputs in;
    in.in_valid = true;
    in.line_start = x == 0;
    in.score_en = score;
    in.nms_en = nms;
    if (window)
        for (int r = 0; r < kWindowLines; ++r)
            in.column |= std::uint64_t(window[std::size_t(r) * width_ + x]) << (8 * r);
    return in;
}

void FastRtl::count(FastActivity& activity, bool score) {
    const FastOutputs o = pins_->outputs();
    activity.full_tests += o.full_tests - full_tests_;  // the 32-bit counters wrap: the difference does not
    activity.corners += o.corners - corners_;
    full_tests_ = o.full_tests;
    corners_ = o.corners;
    if (score) activity.pixels_tested += std::uint64_t(width_ - 6);
}

std::uint64_t FastRtl::line(const std::uint8_t* window, bool score, bool nms, int nms_y, std::vector<Corner>& out,
                            FastActivity& activity) {
    out.clear();
    const std::uint64_t start = clocks_;
    auto collect = [&] {
        const FastOutputs o = pins_->outputs();
        if (o.out_valid) out.push_back({o.out_x, nms_y, o.out_score});
        return o.idle;
    };
    for (int x = 0; x < width_; ++x) {
        pins_->drive(column(window, x, score && window, nms));
        tick();
        collect();
    }
    pins_->drive({});
    for (int drain = 0;; ++drain) {
        if (drain > kMaxDrain) throw std::logic_error("FAST RTL: pipeline still busy 1024 clocks after a line");
        tick();
        if (collect()) break;
    }
    count(activity, score && window);
    return clocks_ - start;
}

std::vector<Corner> FastRtl::detect(const GrayImage& img, int threshold, int border, FastRtlTiming& timing,
                                    FastActivity& activity) {
    begin_level(img.width, threshold, border);
    std::vector<Corner> out;
    timing = {};
    const int w = img.width, h = img.height;
    const std::uint64_t start = clocks_;
    std::uint64_t columns = 0;
    auto collect = [&] {
        const FastOutputs o = pins_->outputs();
        if (o.out_valid) {
            // The clock that captured column out_x + 4 of line L is L * w + out_x + 5 from the
            // start; the decisions come out in order and within a line's time of it.
            const std::uint64_t t = clocks_ - start, ref = std::uint64_t(o.out_x + kLookahead + 1);
            const std::uint64_t l = (t - ref) / std::uint64_t(w);
            const int depth = int(t - (l * std::uint64_t(w) + ref));
            timing.depth_min = out.empty() ? depth : std::min(timing.depth_min, depth);
            timing.depth_max = std::max(timing.depth_max, depth);
            out.push_back({o.out_x, int(l) - 1, o.out_score});
        }
        return o.idle;
    };
    for (int y = 0; y < h; ++y) {
        const bool score = y >= 3 && y < h - 3, nms = y - 1 >= border && y - 1 < h - border;
        const std::uint8_t* window = score ? img.row(y - 3) : nullptr;
        for (int x = 0; x < w; ++x) {
            pins_->drive(column(window, x, score, nms));
            tick();
            ++columns;
            collect();
        }
        count(activity, score);
    }
    pins_->drive({});
    for (int drain = 0;; ++drain) {
        if (drain > kMaxDrain) throw std::logic_error("FAST RTL: pipeline still busy 1024 clocks after a level");
        tick();
        if (collect()) break;
    }
    count(activity, false);
    timing.total_cycles = clocks_ - start;
    timing.columns = columns;
    return out;
}

}  // namespace orbvp
