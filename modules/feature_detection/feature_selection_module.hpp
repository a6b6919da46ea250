// Feature selection (SystemC), present when features.selection is top_n or grid: after a
// level's detection it reads the level's RAM3 entries (pass 1: the score histogram or the cells'
// lists), resolves what it keeps, then moves each kept entry and its RAM2 sin/cos down to the
// next free slot (pass 2), so that RAM3 and RAM2 hold the kept features first, in raster order.
#pragma once
#include "modules/common/accelerator_block.hpp"

namespace orbvp {

class FeatureSelectionModule : public AcceleratorBlock {
public:
    MemorySocket ram3, ram2;

    FeatureSelectionModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;

private:
    void execute(BlockCommand& c) override;  // SelectFeatures: `count` entries; `produced` kept
    int width_ = 0;
    std::size_t ev_reads_, ev_steps_, ev_moves_, stall_ram3_;
};

}  // namespace orbvp
