#include "modules/feature_detection/feature_detection_params.hpp"

#include <cmath>

namespace orbvp {

int moments_rtl_latency(int cycles_per_feature) { return cycles_per_feature + 1; }

const ParamTable<FeatureDetectionParams>& FeatureDetectionParams::params() {
    static const auto table =
        ParamTable<FeatureDetectionParams>()
            .integer("moments.cycles_per_feature", &FeatureDetectionParams::moments_cycles_per_feature, 1, 1, 1024,
                     "cycles",
                     "cycles the moments unit needs per corner, its folding factor C: rtl/moments_unit.v sums a 1/C "
                     "slice of the disc's lines a clock (C = 1: the whole disc, one corner a clock)")
            .integer("moments.latency_cycles", &FeatureDetectionParams::moments_latency_cycles, 0, 0, 1024, "cycles",
                     "clocks from a corner's window to its m10/m01; 0 = its RTL's, C + 1 (C slices into the line "
                     "sums' registers, then the accumulators: 2 at C = 1)")
            .integer("fast.pipeline_cycles", &FeatureDetectionParams::fast_pipeline_cycles, 6, 0, 1000, "cycles",
                     "clocks a line of FAST + NMS takes beyond one per pixel (fill and drain): the stages of "
                     "modules/feature_detection/rtl/fast_unit.v, which test_fast_rtl measures")
            .choice("fast.impl", &FeatureDetectionParams::fast_impl,
                    {{"model", BlockImpl::Model}, {"rtl", BlockImpl::Rtl}},
                    "FAST segment test, score and NMS: model = the C++ kernel; rtl = its Verilog "
                    "(modules/feature_detection/rtl) Verilated and clocked a pixel a cycle, bit-identical and slower")
            .choice("moments.impl", &FeatureDetectionParams::moments_impl,
                    {{"model", BlockImpl::Model}, {"rtl", BlockImpl::Rtl}},
                    "moments unit: model = the C++ kernel; rtl = its Verilog (modules/feature_detection/rtl/"
                    "moments_unit.v) Verilated and clocked, bit-identical and slower");
    return table;
}

void FeatureDetectionParams::resolve() {
    if (moments_latency_cycles == 0) moments_latency_cycles = moments_rtl_latency(moments_cycles_per_feature);
}

int FeatureDetectionParams::row_cycles(int width, double pixels_per_clock) const {
    return int(std::ceil(width / pixels_per_clock)) + fast_pipeline_cycles;
}

}  // namespace orbvp
