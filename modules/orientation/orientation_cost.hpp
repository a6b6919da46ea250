#pragma once
#include "modules/accelerator/accel_config.hpp"
#include "modules/common/rtl/synth_fit.hpp"
#include "tlm/hw_cost.hpp"

namespace orbvp {
// The orientation unit (modules/orientation/rtl/orientation_unit.v: the word-length truncation,
// 2 squaring multipliers, the square root and 2 dividers, pipelined for one feature a cycle) at
// orientation.word_length (N) and orientation.frac_bits (F), from its Yosys table.
HardwareCost orientation_cost(const AccelConfig& cfg);
// The least-squares fit of that table the model evaluates (quadratic in N and F).
const SynthFit& orientation_synth_fit();
}  // namespace orbvp
