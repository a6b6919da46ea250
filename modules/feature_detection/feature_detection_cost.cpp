#include "modules/feature_detection/feature_detection_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "modules/common/rtl/synth_result.hpp"
#include "modules/feature_detection/moments_kernel.hpp"

namespace orbvp {

HardwareCost feature_detection_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "feature_detection";
    constexpr int kSide = 2 * kPatchRadius + 1;  // 31
    const int level_bits = 8;

    // The FAST unit (segment test, score, 3x3 NMS: modules/feature_detection/rtl/fast_unit.v) as
    // Yosys synthesized it for the ALM (synth_results.csv): one unit per pixel a clock.
    static constexpr SynthResult kFastUnit[] = {
#include "modules/feature_detection/rtl/synth_results.inc"
    };
    const double units = std::max(1.0, std::ceil(cfg.pipeline_pixels_per_clock));
    LogicPart& fast = c.part("fast_unit");
    fast.lut_functions = units * kFastUnit[0].aluts;
    fast.register_bits = units * kFastUnit[0].registers;
    fast.source = "Yosys: modules/feature_detection/rtl/synth_results.csv";
    // The unit's score line buffer: lines y-2 and y-1, a score each per column.
    c.memories.push_back({"nms_score_lines", 2 * level_bits, std::uint64_t(cfg.frame_max_width)});

    // Moments: column sums of the disc (for m10) and row sums (for m01), each column/row an
    // adder tree; then m10 = sum x (col(x) - col(-x)) with x a constant (shift-add) and an
    // adder tree over the 15 weighted pairs; the same for m01. One result per
    // moments.cycles_per_feature cycles: a slower unit reuses a 1/C slice of the trees behind
    // a C:1 multiplexer on RB1.
    double tree = 0;
    for (int v = -kPatchRadius; v <= kPatchRadius; ++v)
        tree += adder_tree_bits(2 * kDiscHalfWidth[std::size_t(std::abs(v))] + 1, level_bits);
    tree *= 2;                            // columns (m10) and rows (m01): the disc is symmetric
    const int sum_bits = level_bits + 5;  // 31 pixels
    double weighted = 0;
    for (int x = 1; x <= kPatchRadius; ++x)  // col(x) - col(-x), then x times it as shift-adds
        weighted += (sum_bits + 1) + (__builtin_popcount(unsigned(x)) - 1) * (sum_bits + 5);
    weighted += adder_tree_bits(kPatchRadius, sum_bits + 5);
    weighted *= 2;
    const int per = cfg.feature_detection.moments_cycles_per_feature;
    LogicPart& mom = c.part("moments");
    mom.adder_bits = (tree + weighted) / per;
    if (per > 1) {
        mom.mux_bits = double(disc_pixel_count()) * level_bits / per;
        mom.mux_inputs = per;
    }
    mom.register_bits = 2.0 * kSide * sum_bits + 2 * 22 + (per > 1 ? 2 * 22 : 0);
    LogicPart& ctl = c.part("corner_control");  // RAM3 address counter, capacity compare, handshake to orientation
    ctl.adder_bits = 2 * 20;
    ctl.register_bits = 20 + 8;
    ctl.lut_functions = 12;

    // In a streaming pipeline the comparators, score trees and NMS switch on every pixel.
    c.events["pixels"] = {{{"fast_unit", 1}}, {{"nms_score_lines", 2}}, {}};
    c.events["segment_tests"] = {{}, {}, {}};  // the score tree switches on every pixel (counted under pixels)
    c.events["corners"] = {{{"corner_control", 0.5}}, {}, {}};
    c.events["features"] = {{{"corner_control", 1}}, {}, {}};
    c.events["features_dropped"] = {{{"corner_control", 0.5}}, {}, {}};
    c.events["moment_macs"] = {{{"moments", 1.0 / disc_pixel_count()}}, {}, {}};
    return c;
}

}  // namespace orbvp
