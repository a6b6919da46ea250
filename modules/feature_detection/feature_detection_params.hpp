// The feature detection block's parameters: a line streams through FAST + NMS at the shared
// pipeline's pixel rate plus the FAST pipeline's depth; the moments unit's cycles per corner.
#pragma once
#include "modules/common/block_impl.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

struct FeatureDetectionParams {
    int moments_cycles_per_feature;
    int fast_pipeline_cycles;  // fill and drain of one line: the depth of rtl/fast_unit.v
    BlockImpl fast_impl;

    FeatureDetectionParams() { params().set_defaults(*this); }
    static const ParamTable<FeatureDetectionParams>& params();
    bool fast_rtl() const { return fast_impl == BlockImpl::Rtl; }
    // Clocks one line of `width` pixels takes at `pixels_per_clock`.
    int row_cycles(int width, double pixels_per_clock) const;
};

}  // namespace orbvp
