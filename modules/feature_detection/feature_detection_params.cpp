#include "modules/feature_detection/feature_detection_params.hpp"

#include <cmath>

namespace orbvp {

const ParamTable<FeatureDetectionParams>& FeatureDetectionParams::params() {
    static const auto table =
        ParamTable<FeatureDetectionParams>()
            .integer("moments.cycles_per_feature", &FeatureDetectionParams::moments_cycles_per_feature, 1, 1, 1024,
                     "cycles",
                     "cycles the moments unit needs per corner: an adder tree over RB1 gives one result a cycle")
            .integer("fast.pipeline_cycles", &FeatureDetectionParams::fast_pipeline_cycles, 6, 0, 1000, "cycles",
                     "clocks a line of FAST + NMS takes beyond one per pixel (fill and drain): the stages of "
                     "modules/feature_detection/rtl/fast_unit.v, which test_fast_rtl measures")
            .choice("fast.impl", &FeatureDetectionParams::fast_impl,
                    {{"model", BlockImpl::Model}, {"rtl", BlockImpl::Rtl}},
                    "FAST segment test, score and NMS: model = the C++ kernel; rtl = its Verilog "
                    "(modules/feature_detection/rtl) Verilated and clocked a pixel a cycle, bit-identical and slower");
    return table;
}

int FeatureDetectionParams::row_cycles(int width, double pixels_per_clock) const {
    return int(std::ceil(width / pixels_per_clock)) + fast_pipeline_cycles;
}

}  // namespace orbvp
