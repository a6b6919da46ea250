// What an extraction gives, level by level: plain data without the configuration's parameter
// code, so that the ARM firmware of extractor.engine=arm (sw/firmware) shares it.
#pragma once
#include <vector>

#include "modules/common/feature.hpp"
#include "modules/common/gray_image.hpp"
#include "modules/feature_detection/fast_kernel.hpp"

namespace orbvp {

struct LevelResult {
    GrayImage image;                // RAM1: the level, unsmoothed
    GrayImage smoothed;             // the Gaussian's output, streamed through LB3/RB3 in hardware
    std::vector<Feature> features;  // kept features, raster order
    int detected = 0;               // corners after NMS and the border rule
    int dropped = 0;                // detected, not kept: beyond features.max_per_level or not selected
    FastActivity fast_activity;
};

struct ExtractResult {
    std::vector<LevelResult> levels;
    int total_features() const;
    int total_dropped() const;
};

}  // namespace orbvp
