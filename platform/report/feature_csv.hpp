// The feature CSV (docs/file-formats.md): other tools read it, so its format is fixed.
#pragma once
#include <string>
#include <vector>

#include "modules/common/feature.hpp"

namespace orbvp {

constexpr const char* kFeatureCsvHeader = "level,x,y,x0,y0,score,angle_deg,descriptor";

// level_scale[k] = scale^k maps level-k pixels to level-0 pixels.
std::string feature_csv(const std::vector<Feature>& features, const std::vector<double>& level_scale);

std::string descriptor_hex(const Descriptor& d);

}  // namespace orbvp
