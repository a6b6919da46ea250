#pragma once
#include "modules/accelerator/accel_config.hpp"
#include "modules/common/rtl/synth_result.hpp"
#include "tlm/hw_cost.hpp"

namespace orbvp {
// The FAST unit (segment test, score, 3x3 non-maximum suppression: its RTL's ALUTs and
// registers as Yosys counts them) with its score lines, and the moments unit (m10, m01 adder
// trees over the 749-pixel disc), all reading RB1. LB1/RB1 are costed as their own module
// (modules/line_buffer/line_buffer_cost.*).
HardwareCost feature_detection_cost(const AccelConfig& cfg);

// The moments unit's structure at a folding factor (rtl/moments_axis.v, per axis): the slots
// (lines a clock) and the leaves of their trees (pixels a clock).
struct MomentsShape {
    int slots = 0, leaves = 0;
};
MomentsShape moments_shape(int cycles_per_feature);
// Its Yosys table (rtl/synth_results_moments.csv, C = 1, 2, 4, 8, 16) at a folding factor: the
// row, linear in C between rows, the C = 16 row beyond (assumption: not synthesized there).
SynthResult moments_synth_point(int cycles_per_feature);
}  // namespace orbvp
