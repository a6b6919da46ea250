// The Verilated parameter points of this build. CMake writes orientation_rtl_models.inc: one
// X(style, word_length, frac_bits, class) per point and the classes' headers, or an empty list when the
// build has no Verilator (then every rtl request is a configuration error, never a fallback).
#include <memory>
#include <vector>

#include "modules/orientation/rtl/orientation_pins.hpp"
#include "orientation_rtl_models.inc"

namespace orbvp {

const std::vector<OrientationRtlPoint>& orientation_rtl_points() {
    static const std::vector<OrientationRtlPoint> points = {
#define ORBVP_POINT(s, n, f, V) {OrientationStyle::s, n, f},
        ORBVP_ORIENTATION_RTL_MODELS(ORBVP_POINT)
#undef ORBVP_POINT
    };
    return points;
}

std::unique_ptr<OrientationPins> make_orientation_pins(const OrientationRtlPoint& p) {
#define ORBVP_MAKE(s, n, f, V)                                                    \
    if (p.style == OrientationStyle::s && p.word_length == n && p.frac_bits == f) \
        return std::make_unique<VerilatedOrientation<V>>(f);
    ORBVP_ORIENTATION_RTL_MODELS(ORBVP_MAKE)
#undef ORBVP_MAKE
    (void)p;
    return nullptr;
}

}  // namespace orbvp
