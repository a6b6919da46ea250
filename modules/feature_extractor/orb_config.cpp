#include "modules/feature_extractor/orb_config.hpp"

#include <cmath>
#include <stdexcept>

namespace orbvp {

void OrbConfig::declare(ParamSet& p) {
    p.declare_int("pyramid.levels", 2, 1, 16,
                  "pyramid levels; the paper's design has 2 (640x480 and 533x400)");
    p.declare_real("pyramid.scale", 1.2, 1.01, 4.0, "scale factor between levels (paper: 1.2)");
    p.declare_choice("pyramid.rule", "linear_exact", {"linear_exact", "hw_step"},
                     "bilinear rule: OpenCV INTER_LINEAR_EXACT (scale src/dst per axis, Q8 weights) or a fixed "
                     "Q16 step of pyramid.scale with truncated Q8 weights");
    p.declare_int("fast.threshold", 20, 0, 255,
                  "FAST-9/16 intensity threshold (paper silent; 20 is OpenCV's and ORB-SLAM2's default)");
    p.declare_int("features.border", 31, 15, 64,
                  "keypoints lie this far inside the level: keeps the 31x31 patch and the rotated pattern in "
                  "the level; 31 is OpenCV's edgeThreshold, so keypoints compare one to one");
    p.declare_int("features.max_per_level", 4096, 1, 1 << 20,
                  "RAM3 / Output Buffer capacity in features per level; beyond it features are dropped (raster "
                  "order) and counted in the overflow status");
    p.declare_int("orientation.word_length", 8, 4, 21,
                  "N, bits kept of the moments after dropping common leading zeros (paper: 8)");
    p.declare_int("orientation.frac_bits", 14, 6, 20,
                  "fraction bits of sin/cos in RAM2: Q1.14 fits a 16-bit word (paper silent)");
    p.declare_choice("gaussian.kernel", "exact256", {"exact256", "rounded257"},
                     "7x7 sigma-2 Q8 taps: exact256 = 18,34,48,56,48,34,18 (unity gain, OpenCV's bit-exact "
                     "GaussianBlur); rounded257 = 18,34,49,55,49,34,18 (per-tap rounding, sepFilter2D's fixed point)");
    p.declare_choice("descriptor.rotation", "steer", {"steer", "paper"},
                     "steer: x'=x cos-y sin, y'=x sin+y cos (rotation invariant, as OpenCV); paper: eq. (4) "
                     "literally, which turns the pattern the wrong way");
    p.declare_choice("descriptor.polarity", "paper", {"paper", "opencv"},
                     "bit = 1 when I(A) >= I(B) (paper eq. 3) or when I(A) < I(B) (OpenCV)");
    p.declare_text("descriptor.pattern", "gaussian",
                   "BRIEF pairs: 'gaussian' = the built-in table (sigma 31/5, seed 0x4F524256) or a file "
                   "of 256 lines 'x1 y1 x2 y2'");
    p.declare_choice("descriptor.pattern_region", "square", {"square", "disc"},
                     "where the built-in pattern's points lie: square = the 31x31 patch (0.92-1.03 of OpenCV's "
                     "correct matches on Oxford graf/boat; LB3/RB3 grow to the rotated reach: 43 lines for the built-in pattern), disc = "
                     "the radius-15 circle (fits the paper's 31-line LB3, 0.80-0.94 of OpenCV's matches)");
}

OrbConfig OrbConfig::from(const ParamSet& p) {
    OrbConfig c;
    c.levels = int(p.get_int("pyramid.levels"));
    c.scale = p.get_real("pyramid.scale");
    c.resize_rule = p.get_text("pyramid.rule") == "hw_step" ? ResizeRule::HardwareStep : ResizeRule::LinearExact;
    c.fast_threshold = int(p.get_int("fast.threshold"));
    c.border = int(p.get_int("features.border"));
    c.max_per_level = int(p.get_int("features.max_per_level"));
    c.orientation.word_length = int(p.get_int("orientation.word_length"));
    c.orientation.frac_bits = int(p.get_int("orientation.frac_bits"));
    c.gaussian = p.get_text("gaussian.kernel") == "rounded257" ? GaussianCoefficients::Rounded257
                                                                : GaussianCoefficients::Exact256;
    c.rotation = p.get_text("descriptor.rotation") == "paper" ? RotationSense::PaperLiteral : RotationSense::Steer;
    c.polarity = p.get_text("descriptor.polarity") == "opencv" ? BitPolarity::OpenCv : BitPolarity::Paper;
    c.pattern_source = p.get_text("descriptor.pattern");
    try {
        const PatternRegion region =
            p.get_text("descriptor.pattern_region") == "disc" ? PatternRegion::Disc : PatternRegion::Square;
        c.pattern = c.pattern_source == "gaussian" ? gaussian_pattern(kDefaultPatternSeed, region)
                                                   : load_pattern(c.pattern_source);
    } catch (const std::runtime_error& e) {
        throw ParamError(std::string("descriptor.pattern: ") + e.what());
    }
    // Rounded rotated points reach at most ceil(radius); the moments disc needs 15.
    const int needed = std::max(15, int(std::ceil(pattern_radius(c.pattern))));
    if (c.border < needed)
        throw ParamError("features.border = " + std::to_string(c.border) + ": the pattern's rotated points reach " +
                         std::to_string(needed) + " pixels from the keypoint; expected at least " +
                         std::to_string(needed));
    return c;
}

}  // namespace orbvp
