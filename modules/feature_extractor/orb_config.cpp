#include "modules/feature_extractor/orb_config.hpp"

#include <cmath>
#include <stdexcept>

namespace orbvp {

const ParamTable<OrbConfig>& OrbConfig::params() {
    static const auto table =
        ParamTable<OrbConfig>()
            .integer("pyramid.levels", &OrbConfig::pyramid_levels, 2, 1, 16, "",
                     "pyramid levels; the paper's design has 2 (640x480 and 533x400)")
            .real("pyramid.scale", &OrbConfig::pyramid_scale, 1.2, 1.01, 4.0, "",
                  "scale factor between levels (paper: 1.2)")
            .choice("pyramid.rule", &OrbConfig::pyramid_rule,
                    {{"linear_exact", ResizeRule::LinearExact}, {"hw_step", ResizeRule::HardwareStep}},
                    "bilinear rule: OpenCV INTER_LINEAR_EXACT (scale src/dst per axis, Q8 weights) or a fixed "
                    "Q16 step of pyramid.scale with truncated Q8 weights")
            .integer("fast.threshold", &OrbConfig::fast_threshold, 20, 0, 255, "gray levels",
                     "FAST-9/16 intensity threshold (paper silent; 20 is OpenCV's and ORB-SLAM2's default)")
            .range(7, 30, "ORB-SLAM2's minThFAST 7 to iniThFAST 20, and above it to 30 (assumption)")
            .integer("features.border", &OrbConfig::features_border, 31, 15, 64, "px",
                     "keypoints lie this far inside the level: keeps the 31x31 patch and the rotated pattern in "
                     "the level; 31 is OpenCV's edgeThreshold, so keypoints compare one to one")
            .integer("features.max_per_level", &OrbConfig::features_max_per_level, 4096, 1, 1 << 20, "features",
                     "RAM3 / Output Buffer capacity in features per level; beyond it features are dropped (raster "
                     "order) and counted in the overflow status")
            .nest(&OrbConfig::selection, SelectionConfig::params())
            .nest(&OrbConfig::orientation, OrientationConfig::params())
            .choice("gaussian.kernel", &OrbConfig::gaussian_kernel,
                    {{"exact256", GaussianCoefficients::Exact256}, {"rounded257", GaussianCoefficients::Rounded257}},
                    "7x7 sigma-2 Q8 taps: exact256 = 18,34,48,56,48,34,18 (unity gain, OpenCV's bit-exact "
                    "GaussianBlur); rounded257 = 18,34,49,55,49,34,18 (per-tap rounding, sepFilter2D's fixed point)")
            .choice("descriptor.rotation", &OrbConfig::descriptor_rotation,
                    {{"steer", RotationSense::Steer},
                     {"paper", RotationSense::PaperLiteral},
                     {"rs_brief", RotationSense::RsBrief}},
                    "steer: x'=x cos-y sin, y'=x sin+y cos (rotation invariant, as OpenCV); paper: eq. (4) "
                    "literally, which turns the pattern the wrong way; rs_brief: a rotationally symmetric pattern "
                    "(8 base pairs turned by 32 steps of 2 pi/32) whose unturned tests' bits are rotated by the "
                    "angle's bin (descriptor.pattern must be gaussian: the base pairs come from its seed)")
            .choice("descriptor.polarity", &OrbConfig::descriptor_polarity,
                    {{"paper", BitPolarity::Paper}, {"opencv", BitPolarity::OpenCv}},
                    "bit = 1 when I(A) >= I(B) (paper eq. 3) or when I(A) < I(B) (OpenCV)")
            .text("descriptor.pattern", &OrbConfig::descriptor_pattern, "gaussian",
                  "BRIEF pairs: 'gaussian' = the built-in table (sigma 31/5, seed 0x4F524256) or a file "
                  "of 256 lines 'x1 y1 x2 y2'")
            .choice("descriptor.pattern_region", &OrbConfig::descriptor_pattern_region,
                    {{"square", PatternRegion::Square}, {"disc", PatternRegion::Disc}},
                    "where the built-in pattern's points lie: square = the 31x31 patch (0.92-1.03 of OpenCV's "
                    "correct matches on Oxford graf/boat; LB3/RB3 grow to the rotated reach: 43 lines for the built-in "
                    "pattern), disc = the radius-15 circle (fits the paper's 31-line LB3, 0.80-0.94 of OpenCV's "
                    "matches)");
    return table;
}

OrbConfig::OrbConfig() { params().set_defaults(*this); }

void OrbConfig::declare(ParamSet& p) { params().declare(p); }

OrbConfig OrbConfig::from(const ParamSet& p) {
    OrbConfig c;
    params().read(p, c);
    c.complete();
    return c;
}

void OrbConfig::complete() {
    if (descriptor_rotation == RotationSense::RsBrief) {
        if (descriptor_pattern != "gaussian")
            throw ParamError(key_of(&OrbConfig::descriptor_pattern) + " = " + descriptor_pattern +
                             ": descriptor.rotation = rs_brief makes its own symmetric pattern; expected gaussian");
        pattern = rs_brief_pattern(kDefaultPatternSeed);
    } else try {
            pattern = descriptor_pattern == "gaussian"
                          ? gaussian_pattern(kDefaultPatternSeed, descriptor_pattern_region)
                          : load_pattern(descriptor_pattern);
        } catch (const std::runtime_error& e) {
            throw ParamError(key_of(&OrbConfig::descriptor_pattern) + ": " + e.what());
        }
    // Rounded rotated points reach at most ceil(radius); the moments disc needs 15.
    const int needed = std::max(15, int(std::ceil(pattern_radius(pattern))));
    if (features_border < needed)
        throw ParamError(key_of(&OrbConfig::features_border) + " = " + std::to_string(features_border) +
                         ": the pattern's rotated points reach " + std::to_string(needed) +
                         " pixels from the keypoint; expected at least " + std::to_string(needed));
}

}  // namespace orbvp
