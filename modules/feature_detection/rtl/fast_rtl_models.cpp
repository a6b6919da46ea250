// The Verilated FAST unit of this build. CMake writes fast_rtl_models.inc: X(class) and the
// class's header when the build Verilated the unit, an empty list otherwise (then every
// fast.impl = rtl request is a configuration error, never a fallback).
#include <memory>

#include "fast_rtl_models.inc"
#include "modules/feature_detection/rtl/fast_pins.hpp"

namespace orbvp {

std::unique_ptr<FastPins> make_fast_pins() {
#define ORBVP_MAKE(V) return std::make_unique<VerilatedFast<V>>();
    ORBVP_FAST_RTL_MODELS(ORBVP_MAKE)
#undef ORBVP_MAKE
    return nullptr;
}

}  // namespace orbvp
