// Feature detection module (SystemC): LB1 (31 lines, a LineBufferModule on socket `lb1`) and its
// RB1 window, read through DMI, feed FAST-9 + 3x3 NMS and the moments unit. Each DetectRow
// shifts one level line into LB1; the row at LB1's centre
// is then final: its corners get m10/m01 from the 31x31 window and go to RAM3 (capacity
// permitting, else they are dropped and counted), and the orientation module is told to
// compute their sin/cos into RAM2.
#pragma once
#include <memory>
#include <vector>

#include "modules/common/accelerator_block.hpp"
#include "modules/feature_detection/fast_kernel.hpp"
#include "modules/feature_detection/fast_score_queue.hpp"
#include "modules/feature_detection/rtl/fast_rtl.hpp"
#include "modules/feature_detection/rtl/moments_rtl.hpp"
#include "modules/line_buffer/line_buffer_port.hpp"

namespace orbvp {

class FeatureDetectionModule : public AcceleratorBlock {
public:
    MemorySocket ram1, ram3, orientation;
    LineBufferPort lb1;

    FeatureDetectionModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;
    std::uint64_t storage_bytes() const override;

private:
    void execute(BlockCommand& c) override;
    void begin(BlockCommand& c);
    void detect_row(BlockCommand& c);
    int* scores(int row) { return &score_lines_[std::size_t(((row % 3) + 3) % 3) * width_]; }

    std::unique_ptr<FastDetector> fast_;
    std::unique_ptr<FastRtl> fast_rtl_;            // fast.impl = rtl: the clocked Verilated unit scores and suppresses
    std::unique_ptr<MomentsRtl> moments_rtl_;      // moments.impl = rtl: the clocked Verilated moments unit
    std::unique_ptr<FastScoreQueue> score_queue_;  // fast.score_per_cycle > 0
    std::vector<int> score_lines_;                 // FAST scores of the last three rows, for NMS
    std::vector<std::uint8_t> line_;
    std::vector<Corner> corners_;
    int level_ = 0, width_ = 0, height_ = 0, capacity_ = 0, stored_ = 0;
    FastActivity fast_activity_;
    tlm::tlm_generic_payload orient_payload_;  // for the commands to the orientation unit
    std::size_t ev_pixels_, ev_full_tests_, ev_corners_, ev_features_, ev_dropped_, ev_moment_px_, stall_ram1_,
        stall_ram3_, ev_queued_ = 0, stall_scorer_ = 0;
};

}  // namespace orbvp
