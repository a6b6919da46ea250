// The descriptor module (SystemC). Describe reads the feature's (x, y) from RAM3 and sin/cos
// from RAM2, rotates the 512 pattern points, makes the 256 tests on its RB3 window and writes
// the 48-byte record into the Output Buffer. The window is LB3's (socket `lb3`, read through
// DMI: descriptor.buffering = synchronized, the Control Unit holds LB3 with the feature's row
// at its centre), or a patch loaded line by line from the whole-image RAM (socket `image_ram`,
// whole_image) into RB3 before the tests.
#pragma once
#include <vector>

#include "modules/common/accelerator_block.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"
#include "modules/descriptor/rtl/descriptor_rtl.hpp"
#include "modules/line_buffer/line_buffer_port.hpp"

namespace orbvp {

class DescriptorModule : public AcceleratorBlock {
public:
    LineBufferPort lb3;
    OptionalMemorySocket image_ram;
    OptionalMemorySocket patch_buffer;  // descriptor.buffering = decoupled: the queued features' patches
    MemorySocket ram3, ram2, output_buffer;

    DescriptorModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;

private:
    void execute(BlockCommand& c) override;
    void describe_feature(BlockCommand& c);
    // The window centred on (x, y), at `stride`, and the end of what may be read of it: from
    // LB3, or loaded from the whole-image RAM (its port cycles in `load`). nullptr if the
    // buffer does not hold it.
    const std::uint8_t* window_at(int x, int y, int& stride, const std::uint8_t*& end, std::uint64_t& load,
                                  BlockCommand& c);

    RotatedPattern points_;               // the rotated pattern of the current feature
    const bool rs_brief_;                 // descriptor.rotation = rs_brief: points_ never turn
    std::unique_ptr<DescriptorRtl> rtl_;  // descriptor.impl = rtl: the clocked Verilated engine
    std::vector<std::uint8_t> patch_;     // RB3 loaded from the whole-image RAM
    sc_core::sc_time image_ram_free_;     // when the whole-image RAM's read port is free again
    int level_ = 0, width_ = 0, height_ = 0;
    std::size_t ev_features_, ev_tests_, ev_rotations_, ev_patch_bytes_, stall_image_ram_;
};

}  // namespace orbvp
