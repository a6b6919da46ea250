#pragma once
#include "modules/accelerator/accel_config.hpp"
#include "tlm/hw_cost.hpp"

namespace orbvp {
// The DMA engine: AXI master FSM, address and length counters, a bus-wide data register.
HardwareCost dma_cost(const AccelConfig& cfg);
}  // namespace orbvp
