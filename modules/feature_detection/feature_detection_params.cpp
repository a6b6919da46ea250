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
            .real("fast.score_per_cycle", &FeatureDetectionParams::fast_score_per_cycle, 0, 0, 16, "candidates/cycle",
                  "candidates (pixels that pass the segment test) the FAST scorer scores a cycle, behind a queue of "
                  "fast.score_queue_depth: a row whose candidates cluster stalls the stream. 0 = a score tree per "
                  "pixel (rtl/fast_unit.v, the paper's streaming unit): never stalls")
            .integer("fast.score_queue_depth", &FeatureDetectionParams::fast_score_queue_depth, 4, 1, 256, "candidates",
                     "candidates waiting for the scorer with fast.score_per_cycle > 0, besides the one it scores "
                     "(assumption: a register FIFO of 4, each entry a candidate's 16 circle pixels, centre and "
                     "column, 149 bits; a deeper one would be a RAM)")
            .range(4, 4, "not sampled: the depth is a design choice, not a tolerance")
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

void FeatureDetectionParams::resolve(const ParamSet& p) {
    if (score_queue() && fast_rtl())
        throw p.invalid(key_of(&FeatureDetectionParams::fast_score_per_cycle),
                        "0 with fast.impl = rtl (the Verilog unit scores every pixel)");
    if (moments_latency_cycles == 0) moments_latency_cycles = moments_rtl_latency(moments_cycles_per_feature);
}

int FeatureDetectionParams::row_cycles(int width, double pixels_per_clock) const {
    return int(std::ceil(width / pixels_per_clock)) + fast_pipeline_cycles;
}

}  // namespace orbvp
