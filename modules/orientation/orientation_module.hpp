// Orientation module (SystemC): reads a corner's moments from RAM3, truncates them to the
// word length, computes sin/cos (2 multipliers, 1 square root, 2 dividers; orientation.rtl_style:
// pipelined, a feature every cycle, or iterative, a feature every `initiation_interval` cycles,
// the later ones waiting in RAM3) and writes them to RAM2 `orientation.latency_cycles` later.
#pragma once
#include <memory>

#include "modules/common/accelerator_block.hpp"
#include "modules/orientation/rtl/orientation_rtl.hpp"

namespace orbvp {

class OrientationModule : public AcceleratorBlock {
public:
    MemorySocket ram3, ram2;

    OrientationModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;

private:
    void execute(BlockCommand& c) override;
    std::size_t ev_features_, ev_multiplies_, ev_divides_, ev_sqrts_;
    std::size_t stall_busy_ = 0;
    sc_core::sc_time free_at_;             // when the unit takes its next feature
    sc_core::sc_time waited_until_;        // the end of the last wait counted as a stall
    std::unique_ptr<OrientationRtl> rtl_;  // orientation.impl = rtl: the clocked Verilated unit
};

}  // namespace orbvp
