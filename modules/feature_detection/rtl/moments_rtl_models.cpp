// The Verilated folding factors of this build. CMake writes moments_rtl_models.inc: one X(C, class)
// per point and the classes' headers, or an empty list when the build has no Verilator (then every
// moments.impl = rtl request is a configuration error, never a fallback).
#include <memory>
#include <vector>

#include "modules/feature_detection/rtl/moments_pins.hpp"
#include "moments_rtl_models.inc"

namespace orbvp {

const std::vector<int>& moments_rtl_points() {
    static const std::vector<int> points = {
#define ORBVP_POINT(c, V) c,
        ORBVP_MOMENTS_RTL_MODELS(ORBVP_POINT)
#undef ORBVP_POINT
    };
    return points;
}

std::unique_ptr<MomentsPins> make_moments_pins(int cycles_per_feature) {
#define ORBVP_MAKE(c, V) \
    if (cycles_per_feature == c) return std::make_unique<VerilatedMoments<V>>();
    ORBVP_MOMENTS_RTL_MODELS(ORBVP_MAKE)
#undef ORBVP_MAKE
    (void)cycles_per_feature;
    return nullptr;
}

}  // namespace orbvp
