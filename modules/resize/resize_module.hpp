// Resize module (SystemC): builds pyramid level k in RAM1 from level k-1, one output line at a
// time, keeping the two source lines it interpolates between. A command builds the whole level,
// or (count > 0) output lines [row, row + count): the overlapped schedule hands it a few lines
// at a time while another level is extracted; the line registers carry over between them.
// With input.path = ddr_stream it reads the level's stream (socket ram1 is the stream buffer)
// and writes each output line into the write-back buffer (socket writeback), from which the
// DMA takes it to DDR.
#pragma once
#include <vector>

#include "modules/common/accelerator_block.hpp"

namespace orbvp {

class ResizeModule : public AcceleratorBlock {
public:
    MemorySocket ram1;
    OptionalMemorySocket writeback;

    ResizeModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;
    std::uint64_t storage_bytes() const override { return 2 * std::uint64_t(cfg_.frame_max_width); }

private:
    void execute(BlockCommand& c) override;
    struct HeldLine {
        int line = -1;
        std::vector<std::uint8_t> px;
    };
    HeldLine held_[2];  // the two source line registers
    std::size_t ev_pixels_, ev_lines_read_, stall_ram1_;
};

}  // namespace orbvp
