// Second stage of the synchronized shifting line buffers and the descriptor module (SystemC):
// LB3 (31 smoothed lines, socket `lines`) and its RB3 window (31x31 bytes). Describe reads the
// feature's (x, y) from RAM3 and sin/cos from RAM2, rotates the 512 pattern points, makes the
// 256 tests on RB3 and writes the 48-byte record into the Output Buffer.
#pragma once
#include <vector>

#include "modules/common/accelerator_block.hpp"
#include "modules/common/line_buffer.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"

namespace orbvp {

class DescriptorModule : public AcceleratorBlock {
public:
    tlm_utils::simple_target_socket<DescriptorModule> lines;
    MemorySocket ram3, ram2, output_buffer;

    DescriptorModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    std::uint64_t storage_bytes() const override;
    const LineBuffer& lb3() const { return lb3_; }

private:
    void execute(BlockCommand& c) override;
    void describe_feature(BlockCommand& c);
    void line_in(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);

    LineBuffer lb3_;
    RotatedPattern points_;  // the rotated pattern of the current feature
    int level_ = 0, width_ = 0, last_row_ = -1;
    std::size_t ev_features_, ev_tests_, ev_rotations_, ev_shifts_;
};

}  // namespace orbvp
