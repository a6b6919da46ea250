#pragma once
#include "modules/accelerator/accel_config.hpp"
#include "modules/common/rtl/synth_fit.hpp"
#include "tlm/hw_cost.hpp"

namespace orbvp {
// The descriptor engines (modules/descriptor/rtl/descriptor_engine.v: descriptor.tests_per_cycle
// lanes, each rotating its test's 2 points and reading them from RB3 through 2 window-to-byte
// multiplexers, then comparing) from their Yosys table, the descriptor registers, and the
// pattern ROM. LB3/RB3 are costed as their own module (synchronized) or RB3 here, loaded from
// the whole-image RAM (whole_image).
HardwareCost descriptor_cost(const AccelConfig& cfg);
// The least-squares fit of that table the model evaluates (T, F, H).
const SynthFit& descriptor_synth_fit();
}  // namespace orbvp
