// First stage of the synchronized shifting line buffers (SystemC): each ShiftRow shifts the
// level's lines it needs from RAM1 into LB2 (7 lines, a LineBufferModule on socket `lb2`), runs
// the 7x7 Gaussian over its RB2 window and sends the smoothed line on: into LB3 (socket `lb3`,
// descriptor.buffering = synchronized) or into the whole-image RAM at its line (socket
// `image_ram`, whole_image). While the descriptor works on a feature the Control Unit holds
// LB2 and LB3 and sends no ShiftRow: both stages hold together.
#pragma once
#include <vector>

#include "modules/common/accelerator_block.hpp"
#include "modules/gaussian/gaussian_kernel.hpp"
#include "modules/line_buffer/line_buffer_port.hpp"

namespace orbvp {

class GaussianModule : public AcceleratorBlock {
public:
    MemorySocket ram1;
    LineBufferPort lb2, lb3;
    OptionalMemorySocket image_ram;

    GaussianModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;

private:
    void execute(BlockCommand& c) override;
    void shift_row(BlockCommand& c);

    GaussianFilter filter_;
    // Horizontal pass of the lines in LB2, by line number mod 8: RB2's row sums, kept so that
    // each line is filtered horizontally once (the same arithmetic as a 7x7 window).
    std::vector<std::uint16_t> hsum_;
    std::vector<std::uint8_t> line_, smoothed_;
    int level_ = 0, width_ = 0, height_ = 0, loaded_ = 0;
    std::size_t ev_pixels_, stall_ram1_;
};

}  // namespace orbvp
