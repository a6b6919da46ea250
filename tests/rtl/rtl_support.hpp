// What the RTL suites share: the keypoints of real frames their units are checked on.
#pragma once
#include <string>
#include <vector>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "modules/common/image_io.hpp"

namespace orbvp::test {

// visit(level image, feature) for every keypoint the reference model keeps on both levels of
// real frames: three TUM fr3 office, two TUM fr1 desk and Oxford graf 1.
template <class Visit>
void for_each_keypoint(Visit visit) {
    const std::vector<std::string> frames = {
        "scenarios/frames/tum_fr3_office/1341847980.722988.png",
        "scenarios/frames/tum_fr3_office/1341847988.769740.png",
        "scenarios/frames/tum_fr3_office/1341847996.874766.png",
        "tests/data/tum_fr1_desk/01.png",
        "tests/data/tum_fr1_desk/03.png",
        "tests/data/oxford/graf/img1.png",
    };
    const OrbExtractor ex{OrbConfig{}};
    for (const auto& path : frames) {
        const auto pyramid = ex.build_pyramid(load_gray_image(path));
        for (int level = 0; level < int(pyramid.size()); ++level) {
            const GrayImage& img = pyramid[std::size_t(level)];
            for (const Feature& f : ex.detect_level(level, img).features) visit(img, f);
        }
    }
}

}  // namespace orbvp::test
