#pragma once
#include "modules/accelerator/accel_config.hpp"
#include "tlm/hw_cost.hpp"

namespace orbvp {
// The selection unit of features.selection: top_n a score histogram (a counter RAM, its
// incrementer, the scan's accumulator and compare); grid the cells' lists of their strongest
// (a RAM of per_cell index/score slots per cell, the cell index, the weakest-slot compare);
// both the address counters of the compaction pass. Absent (no parts) with raster.
HardwareCost feature_selection_cost(const AccelConfig& cfg);
}  // namespace orbvp
