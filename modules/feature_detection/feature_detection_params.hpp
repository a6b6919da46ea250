// The feature detection block's parameters: a line streams through FAST + NMS at the shared
// pipeline's pixel rate plus the FAST pipeline's depth; the moments unit's cycles per corner and
// the latency of a corner's moments.
#pragma once
#include "modules/common/block_impl.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

// Clocks from a corner's window to its moments in rtl/moments_unit.v folded by `cycles_per_feature`
// (C slices into stage 1, then the accumulating stage 2): C + 1. The unit takes a corner every C clocks.
int moments_rtl_latency(int cycles_per_feature);

struct FeatureDetectionParams {
    int moments_cycles_per_feature;
    int moments_latency_cycles;   // 0: the RTL's (resolve() puts it in)
    int fast_pipeline_cycles;     // fill and drain of one line: the depth of rtl/fast_unit.v
    double fast_score_per_cycle;  // 0: a score tree per pixel (no queue)
    int fast_score_queue_depth;
    BlockImpl fast_impl, moments_impl;

    FeatureDetectionParams() { params().set_defaults(*this); }
    static const ParamTable<FeatureDetectionParams>& params();
    bool fast_rtl() const { return fast_impl == BlockImpl::Rtl; }
    bool moments_rtl() const { return moments_impl == BlockImpl::Rtl; }
    // The scorer sits behind a queue (fast.score_per_cycle > 0).
    bool score_queue() const { return fast_score_per_cycle > 0; }
    // Puts the RTL's latency in for a moments latency of 0; refuses a score queue with the RTL unit.
    void resolve(const ParamSet& p);
    // Clocks one line of `width` pixels takes at `pixels_per_clock`.
    int row_cycles(int width, double pixels_per_clock) const;
};

}  // namespace orbvp
