// Every choice of the reference model, as one typed struct, read from the parameter set.
#pragma once
#include <string>

#include "modules/descriptor/brief_pattern.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"
#include "modules/descriptor/rs_brief.hpp"
#include "modules/feature_detection/feature_selection_params.hpp"
#include "modules/gaussian/gaussian_kernel.hpp"
#include "modules/orientation/orientation_kernel.hpp"
#include "modules/resize/resize_kernel.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

// Input frames the model accepts (any OpenCV-readable image is converted to gray first).
constexpr int kMinImageSide = 64;
constexpr int kMaxImageSide = 8192;

// The fields follow their keys (pyramid.levels: pyramid_levels); their defaults, ranges and
// reasons are the lines of params().
struct OrbConfig {
    int pyramid_levels;
    double pyramid_scale;
    ResizeRule pyramid_rule;
    int fast_threshold;
    int features_border;
    int features_max_per_level;
    SelectionConfig selection;
    OrientationConfig orientation;
    GaussianCoefficients gaussian_kernel;
    RotationSense descriptor_rotation;
    BitPolarity descriptor_polarity;
    std::string descriptor_pattern;  // "gaussian" or a file path
    PatternRegion descriptor_pattern_region;
    BriefPattern pattern;  // the pairs descriptor_pattern names, loaded by from()

    OrbConfig();
    static const ParamTable<OrbConfig>& params();
    static void declare(ParamSet& params);
    // Reads the keys back; loads the pattern; checks the cross-parameter rules (border vs pattern).
    // Throws ParamError naming the key.
    static OrbConfig from(const ParamSet& params);
    // What from() does after reading the keys (also when a containing configuration read them).
    void complete();
};

}  // namespace orbvp
