// The clocked adapter of the Verilated FAST unit (fast_unit.v): it owns the unit's clock, feeds
// it one column of the 7-line window a clock and collects the NMS decisions, so that the
// FeatureDetectionModule can use the RTL in place of FastDetector behind the same TLM sockets,
// with the clocks the RTL really takes. As for the orientation unit, the clock is the adapter's
// loop, not an sc_clock (two kernel events a cycle would cost more than the RTL itself).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "modules/common/gray_image.hpp"
#include "modules/feature_detection/fast_kernel.hpp"
#include "modules/feature_detection/rtl/fast_pins.hpp"

namespace orbvp {

// What streaming a whole level back to back measured on the RTL.
struct FastRtlTiming {
    std::uint64_t total_cycles = 0;    // first column in to the pipeline empty
    std::uint64_t columns = 0;         // columns presented, one a clock
    int depth_min = 0, depth_max = 0;  // clocks from the column completing a decision to its output
};

class FastRtl {
public:
    // Throws ParamError naming fast.impl when this build has no Verilated unit.
    FastRtl();
    // The same check without building anything: what AccelConfig runs before a simulation starts.
    static void require();

    // A new level: the unit's static ports. Throws std::invalid_argument outside the unit's range.
    void begin_level(int width, int threshold, int border);
    // One line alone, as the platform's DetectRow streams it: `window` holds lines y-3..y+3 at
    // stride width (nullptr: nothing to score, zeros go in), `score` says line y is scored and
    // `nms` that line y-1 (= nms_y) may hold features; clocks until the pipeline is empty.
    // `out` gets line y-1's features; returns the clocks the line took.
    std::uint64_t line(const std::uint8_t* window, bool score, bool nms, int nms_y, std::vector<Corner>& out,
                       FastActivity& activity);
    // A whole level with the lines back to back, one column a clock: the features in raster
    // order (what FastDetector::detect gives) and the measured timing.
    std::vector<Corner> detect(const GrayImage& img, int threshold, int border, FastRtlTiming& timing,
                               FastActivity& activity);

private:
    FastInputs column(const std::uint8_t* window, int x, bool score, bool nms) const;
    void tick();
    void count(FastActivity& activity, bool score);

    std::unique_ptr<FastPins> pins_;
    int width_ = 0;
    std::uint64_t clocks_ = 0;
    std::uint32_t full_tests_ = 0, corners_ = 0;  // the unit's counters at the last count()
};

}  // namespace orbvp
