// The Verilated parameter points of this build. CMake writes descriptor_rtl_models.inc: one
// X(tests_per_cycle, frac_bits, half, class) per point and the classes' headers, or an empty
// list when the build has no Verilator (then every rtl request is a configuration error).
#include <memory>
#include <vector>

#include "descriptor_rtl_models.inc"
#include "modules/descriptor/rtl/descriptor_pins.hpp"

namespace orbvp {

const std::vector<DescriptorRtlPoint>& descriptor_rtl_points() {
    static const std::vector<DescriptorRtlPoint> points = {
#define ORBVP_POINT(t, f, h, V) {t, f, h},
        ORBVP_DESCRIPTOR_RTL_MODELS(ORBVP_POINT)
#undef ORBVP_POINT
    };
    return points;
}

std::unique_ptr<DescriptorPins> make_descriptor_pins(int tests_per_cycle, int frac_bits) {
#define ORBVP_MAKE(t, f, h, V) \
    if (tests_per_cycle == t && frac_bits == f) return std::make_unique<VerilatedDescriptor<V, t, f, h>>();
    ORBVP_DESCRIPTOR_RTL_MODELS(ORBVP_MAKE)
#undef ORBVP_MAKE
    (void)tests_per_cycle;
    (void)frac_bits;
    return nullptr;
}

}  // namespace orbvp
