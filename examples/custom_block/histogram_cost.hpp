#pragma once
#include "tlm/hw_cost.hpp"

namespace orbvp {
// The histogram: 256 32-bit bins in a RAM (a read and a write per pixel), one incrementer, and
// the line and pixel counters that address RAM1.
HardwareCost histogram_cost();
}  // namespace orbvp
