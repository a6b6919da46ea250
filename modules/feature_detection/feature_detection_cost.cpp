#include "modules/feature_detection/feature_detection_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "modules/common/rtl/synth_result.hpp"
#include "modules/feature_detection/moments_kernel.hpp"

namespace orbvp {

MomentsShape moments_shape(int cycles_per_feature) {
    // Slot j carries lines jC .. jC + C - 1 of the 31 (rtl/moments_axis.v); its tree has a leaf
    // for every position the widest of them covers.
    const int c = cycles_per_feature, side = 2 * kPatchRadius + 1;
    MomentsShape s;
    s.slots = (side + c - 1) / c;
    for (int j = 0; j < s.slots; ++j) {
        int half = 0;
        for (int l = j * c; l < std::min(side, (j + 1) * c); ++l)
            half = std::max(half, kDiscHalfWidth[std::size_t(std::abs(l - kPatchRadius))]);
        s.leaves += 2 * half + 1;
    }
    return s;
}

SynthResult moments_synth_point(int cycles_per_feature) {
    static const std::vector<SynthResult> table = {
#include "modules/feature_detection/rtl/synth_results_moments.inc"
    };
    // ABC maps the weighted sums of stage 2 irregularly from one C to the next (the ALUTs fall
    // by 47 % from C = 2 to 4, by 2 % from 4 to 8), so no smooth form in the structure fits them
    // (a least-squares one in slots, leaves and multiplexer inputs misses by 13 %): the model is
    // the table's row, linear in C between rows, and the most folded row beyond it.
    const double c = cycles_per_feature;
    if (c >= table.back().parameters[0]) return table.back();
    std::size_t i = 1;
    while (table[i].parameters[0] < c) ++i;
    const SynthResult &lo = table[i - 1], &hi = table[i];
    const double t = (c - lo.parameters[0]) / (hi.parameters[0] - lo.parameters[0]);
    auto mix = [t](double a, double b) { return std::round(a + t * (b - a)); };
    return {{cycles_per_feature, 0, 0},
            mix(lo.aluts, hi.aluts),
            mix(lo.registers, hi.registers),
            mix(lo.dsps, hi.dsps),
            mix(lo.memory_bits, hi.memory_bits)};
}

HardwareCost feature_detection_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "feature_detection";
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

    // fast.score_per_cycle > 0: the queue in front of the scorer, a register FIFO of candidates
    // (16 circle pixels, the centre, a 13-bit column) with its read and write pointers and count.
    // The unit above is still costed whole: its Yosys table has a score tree per pixel a clock.
    const FeatureDetectionParams& fd = cfg.feature_detection;
    if (fd.score_queue()) {
        const double entry_bits = 17 * level_bits + 13;
        const double pointer_bits = 3 * std::ceil(std::log2(fd.fast_score_queue_depth + 2.0));
        LogicPart& q = c.part("score_queue");
        q.register_bits = fd.fast_score_queue_depth * entry_bits + pointer_bits;
        q.mux_bits = entry_bits;  // the read port
        q.mux_inputs = fd.fast_score_queue_depth;
        q.adder_bits = pointer_bits;
        // A candidate is written into one entry and read out of it.
        c.events["scored_candidates"] = {{{"score_queue", 2.0 / fd.fast_score_queue_depth}}, {}, {}};
    }

    // The moments unit (rtl/moments_unit.v) as Yosys synthesized it at C = 1, 2, 4, 8, 16
    // (synth_results_moments.csv), at moments.cycles_per_feature.
    const SynthResult unit = moments_synth_point(cfg.feature_detection.moments_cycles_per_feature);
    LogicPart& mom = c.part("moments");
    mom.lut_functions = unit.aluts;
    mom.register_bits = unit.registers;
    mom.source = "Yosys: modules/feature_detection/rtl/synth_results_moments.csv, linear between its rows";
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
