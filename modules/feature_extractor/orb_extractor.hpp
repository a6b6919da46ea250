// The Feature Extractor of the paper as plain C++: resize -> FAST + moments -> orientation ->
// Gaussian -> steered BRIEF, per level, composed from the blocks' kernels. This is the golden
// reference: the SystemC modules call the same kernels, so the platform computes the same bits.
#pragma once
#include <vector>

#include "modules/feature_detection/fast_kernel.hpp"
#include "modules/feature_extractor/extract_result.hpp"
#include "modules/feature_extractor/orb_config.hpp"

namespace orbvp {

class OrbExtractor {
public:
    explicit OrbExtractor(OrbConfig cfg);
    const OrbConfig& config() const { return cfg_; }

    ExtractResult extract(const GrayImage& frame) const;

    // The steps, for the blocks that run them one at a time.
    std::vector<GrayImage> build_pyramid(const GrayImage& frame) const;
    // Detection, capacity, moments and orientation of one level (descriptors left empty).
    LevelResult detect_level(int level, GrayImage image) const;
    // Smooths the level and fills every feature's descriptor.
    void describe_level(LevelResult& lr) const;
    // Descriptor of one feature on a smoothed level.
    Descriptor describe_feature(const GrayImage& smoothed, const Feature& f) const;

    // Level-0 coordinate of a level coordinate (OpenCV's pt * scale^level).
    double to_level0(int level, int v) const;

private:
    OrbConfig cfg_;
    FastDetector fast_;
    GaussianFilter gaussian_;
    RotatedPattern fixed_;  // rs_brief: the pattern's points, never turned
};

// Checks a frame against the accepted size range; throws std::invalid_argument saying why.
void check_frame_size(int width, int height, const OrbConfig& cfg);

}  // namespace orbvp
