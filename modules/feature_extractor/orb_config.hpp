// Every choice of the reference model, as one typed struct, read from the parameter set.
#pragma once
#include <string>

#include "modules/descriptor/brief_pattern.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"
#include "modules/gaussian/gaussian_kernel.hpp"
#include "modules/orientation/orientation_kernel.hpp"
#include "modules/resize/resize_kernel.hpp"
#include "tlm/config/param_set.hpp"

namespace orbvp {

// Input frames the model accepts (any OpenCV-readable image is converted to gray first).
constexpr int kMinImageSide = 64;
constexpr int kMaxImageSide = 8192;

struct OrbConfig {
    int levels = 2;
    double scale = 1.2;
    ResizeRule resize_rule = ResizeRule::LinearExact;
    int fast_threshold = 20;
    int border = 31;
    int max_per_level = 4096;
    OrientationConfig orientation;
    GaussianCoefficients gaussian = GaussianCoefficients::Exact256;
    RotationSense rotation = RotationSense::Steer;
    BitPolarity polarity = BitPolarity::Paper;
    std::string pattern_source = "gaussian";  // "gaussian" or a file path
    BriefPattern pattern;

    // Declares the model's keys with defaults, ranges and reasoning.
    static void declare(ParamSet& params);
    // Reads them back; loads the pattern; checks the cross-parameter rules (border vs pattern).
    // Throws ParamError naming the key.
    static OrbConfig from(const ParamSet& params);
};

}  // namespace orbvp
