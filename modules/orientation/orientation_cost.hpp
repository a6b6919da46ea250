#pragma once
#include "modules/accelerator/accel_config.hpp"
#include "modules/common/rtl/synth_fit.hpp"
#include "tlm/hw_cost.hpp"

namespace orbvp {
// The orientation unit (modules/orientation/rtl: the word-length truncation, 2 squaring
// multipliers, the square root and 2 dividers, pipelined or iterative by orientation.rtl_style)
// at orientation.word_length (N) and orientation.frac_bits (F), from its style's Yosys table.
HardwareCost orientation_cost(const AccelConfig& cfg);
// The least-squares fit of a style's table the model evaluates (quadratic in N and F).
const SynthFit& orientation_synth_fit(OrientationStyle style = OrientationStyle::Pipelined);
}  // namespace orbvp
