// An example of a block added to the accelerator through its registration
// (docs/adding-a-block.md): HISTOGRAM k reads pyramid level k from RAM1 through a RAM1 port,
// a line at a time, and counts its pixels into 256 bins. A line takes what a streaming block's
// line takes (pipeline.pixels_per_clock) or its RAM1 read, whichever is longer.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "modules/common/accelerator_block.hpp"
#include "modules/control_unit/command_list.hpp"

namespace orbvp {

class HistogramModule : public AcceleratorBlock {
public:
    using Bins = std::array<std::uint32_t, 256>;
    static constexpr Opcode kOpcode = kFirstBlockOpcode;

    MemorySocket ram1;

    HistogramModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;
    // The bins of level k's last HISTOGRAM k (empty bins before it).
    Bins bins(int level) const;

private:
    void execute(BlockCommand& c) override;

    std::vector<Bins> bins_;  // by level
    std::vector<std::uint8_t> line_;
    std::size_t ev_pixels_, ev_lines_read_, stall_ram1_;
};

}  // namespace orbvp
