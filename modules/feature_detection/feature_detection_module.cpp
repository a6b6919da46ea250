#include "modules/feature_detection/feature_detection_module.hpp"

#include <algorithm>

#include "modules/common/corner_entry.hpp"
#include "modules/feature_detection/feature_detection_cost.hpp"
#include "modules/feature_detection/moments_kernel.hpp"

namespace orbvp {
namespace {
constexpr int kLb1Lines = 2 * kPatchRadius + 1;  // 31
}

HardwareCost FeatureDetectionModule::cost() const { return feature_detection_cost(cfg_); }

FeatureDetectionModule::FeatureDetectionModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg), ram1("ram1"), ram3("ram3"), orientation("orientation"), lb1("lb1") {
    ev_pixels_ = activity_.declare("pixels");
    ev_full_tests_ = activity_.declare("segment_tests");
    ev_corners_ = activity_.declare("corners");
    ev_features_ = activity_.declare("features");
    ev_dropped_ = activity_.declare("features_dropped");
    ev_moment_px_ = activity_.declare("moment_macs");
    stall_ram1_ = declare_stall(cfg.level_memory());
    stall_ram3_ = declare_stall("ram3_port");
    // Declared only with a queue, so a design without one reports what it always did.
    if (cfg.feature_detection.score_queue()) {
        score_queue_ = std::make_unique<FastScoreQueue>(cfg.feature_detection.fast_score_per_cycle,
                                                        cfg.feature_detection.fast_score_queue_depth);
        ev_queued_ = activity_.declare("scored_candidates");
        stall_scorer_ = declare_stall("fast_scorer");
    }
    // ddr_stream: a line still on its way (the DDR, the bus or the Input Buffer's write port
    // late; the last is the level-memory cause), or not yet fetched: the Input Buffer was full.
    if (cfg.paths.ddr_stream())
        for (const char* cause : {"ddr", "bus", "stream_buffer"}) declare_stall(cause);
    if (cfg.feature_detection.fast_rtl()) fast_rtl_ = std::make_unique<FastRtl>();
    if (cfg.feature_detection.moments_rtl())
        moments_rtl_ = std::make_unique<MomentsRtl>(cfg.feature_detection.moments_cycles_per_feature);
}

std::uint64_t FeatureDetectionModule::storage_bytes() const {
    // Three lines of 8-bit scores for the NMS (LB1 is a module of its own).
    return 3 * std::uint64_t(cfg_.frame_max_width);
}

void FeatureDetectionModule::execute(BlockCommand& c) {
    if (c.op == BlockOp::BeginLevel) begin(c);
    else if (c.op == BlockOp::DetectRow) detect_row(c);
    else c.error = true;
}

void FeatureDetectionModule::begin(BlockCommand& c) {
    level_ = c.level;
    width_ = c.width;
    height_ = c.height;
    capacity_ = c.capacity;
    stored_ = 0;
    if (!fast_ || fast_->threshold() != c.threshold) fast_ = std::make_unique<FastDetector>(c.threshold);
    if (fast_rtl_) fast_rtl_->begin_level(width_, c.threshold, cfg_.orb.features_border);
    if (!lb1.begin(width_)) c.error = true;
    score_lines_.assign(3 * std::size_t(width_), 0);
    line_.resize(width_);
}

void FeatureDetectionModule::detect_row(BlockCommand& c) {
    // Shift level line c.row into LB1.
    const std::uint64_t mem1 =
        access(ram1, tlm::TLM_READ_COMMAND, cfg_.ram1_offset(level_) + std::uint64_t(c.row) * width_, line_.data(),
               unsigned(width_), c);
    const std::uint8_t* window = nullptr;
    if (!lb1.shift_in(c.row, line_.data(), width_, local_from(period_ * double(mem1))) || !(window = lb1.window())) {
        c.error = true;
        return;
    }
    auto lb1_row = [&](int i) { return window + std::size_t(i) * width_; };
    c.produced = c.dropped = 0;
    c.ready_cycles = 0;
    std::uint64_t mem3 = 0,
                  compute = std::uint64_t(cfg_.feature_detection.row_cycles(width_, cfg_.pipeline_pixels_per_clock));
    // Window lines: oldest = c.row - 30. Score row c.row - 14 (needs +-3 lines), then the centre
    // row c.row - 15 has all three score rows and its whole disc: it is final.
    const int scored = c.row - (kPatchRadius - 1), centre = c.row - kPatchRadius;
    const int border = cfg_.orb.features_border;
    const bool scorable = scored >= 3 && scored < height_ - 3;
    const bool final_row = c.row + 1 >= kLb1Lines && centre >= border && centre < height_ - border;
    const FastActivity before = fast_activity_;
    if (fast_rtl_) {
        // The RTL streams every line LB1 takes in and measures its clocks.
        compute = fast_rtl_->line(scorable ? lb1_row(kPatchRadius - 2) : nullptr, scorable, final_row, centre, corners_,
                                  fast_activity_);
    } else if (scorable) {
        fast_->score_line(lb1_row(kPatchRadius + 1), width_, scores(scored), &fast_activity_);
        if (score_queue_) {
            // The scorer's queue full: the stream waits (stall cycles of the row's own work).
            const std::uint64_t wait =
                score_queue_->row_stall_cycles(scores(scored), width_, cfg_.pipeline_pixels_per_clock);
            compute += wait;
            stalls_.add(stall_scorer_, wait);
            activity_.add(ev_queued_, score_queue_->last_candidates());
        }
    } else if (scored >= 0 && scored < height_) {
        std::fill(scores(scored), scores(scored) + width_, 0);
    }
    activity_.add(ev_pixels_, fast_activity_.pixels_tested - before.pixels_tested);
    activity_.add(ev_full_tests_, fast_activity_.full_tests - before.full_tests);
    activity_.add(ev_corners_, fast_activity_.corners - before.corners);
    if (final_row) {
        if (!fast_rtl_) {
            corners_.clear();
            FastDetector::nms_row(scores(centre - 1), scores(centre), scores(centre + 1), width_, centre, border,
                                  corners_);
        }
        std::uint64_t moments_cycles = 0;
        for (const Corner& k : corners_) {
            if (stored_ >= capacity_) {
                ++c.dropped;
                continue;
            }
            // The moments unit takes a corner every moments.cycles_per_feature clocks; its result
            // comes its latency later (the RTL's clocks, counted, with moments.impl = rtl).
            const std::uint8_t* centre = lb1_row(kPatchRadius) + k.x;
            std::uint64_t latency = std::uint64_t(cfg_.feature_detection.moments_latency_cycles);
            const Moments m =
                moments_rtl_ ? moments_rtl_->compute(centre, width_, latency) : disc_moments(centre, width_);
            activity_.add(ev_moment_px_, std::uint64_t(disc_pixel_count()));
            std::uint8_t entry[kCornerEntryBytes];
            encode_corner({k.x, k.y, k.score, m.m10, m.m01}, entry);
            const sc_core::sc_time at = period_ * double(compute + moments_cycles + latency);
            mem3 += access(ram3, tlm::TLM_WRITE_COMMAND, std::uint64_t(stored_) * kCornerEntryBytes, entry,
                           sizeof entry, c, at);
            BlockCommand orient;
            orient.op = BlockOp::Orient;
            orient.index = stored_;
            sc_core::sc_time t = local_from(at);
            const BlockCommand o = send_command(orientation, orient, t, orient_payload_);
            c.ready_cycles = std::max(c.ready_cycles, compute + moments_cycles + latency + o.ready_cycles);
            moments_cycles += cfg_.feature_detection.moments_cycles_per_feature;
            ++stored_;
            ++c.produced;
        }
        activity_.add(ev_features_, std::uint64_t(c.produced));
        activity_.add(ev_dropped_, std::uint64_t(c.dropped));
        compute = std::max(compute, moments_cycles);
    }
    c.cycles = bounded(compute, mem1 + mem3, mem1 >= mem3 ? stall_ram1_ : stall_ram3_);
    c.bound_by = c.cycles > compute ? (mem1 >= mem3 ? cfg_.level_memory() : "ram3_port") : "detection";
}

}  // namespace orbvp
