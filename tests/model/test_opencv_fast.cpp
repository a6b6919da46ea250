// FAST keypoints against cv::FAST(level, 20, nonmax=true) filtered by ORB's border rule
// (31 <= x < W-31, same for y): the (x, y) sets must be equal at every level of every test frame
// (precision and recall 1.0) and the scores identical.
#define BOOST_TEST_MODULE opencv_fast
#include <boost/test/unit_test.hpp>
#include <map>
#include <opencv2/features2d.hpp>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/test_support.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

struct Agreement {
    int ours = 0, theirs = 0, common = 0, score_mismatch = 0;
};

Agreement compare_level(const GrayImage& level, int threshold, int border) {
    std::vector<cv::KeyPoint> kps;
    cv::FAST(to_mat(level), kps, threshold, true);
    std::map<std::pair<int, int>, int> ref;
    for (const auto& k : kps) {
        const int x = int(k.pt.x), y = int(k.pt.y);
        BOOST_REQUIRE(float(x) == k.pt.x && float(y) == k.pt.y);
        if (x >= border && x < level.width - border && y >= border && y < level.height - border)
            ref[{x, y}] = int(k.response);
    }
    const auto corners = FastDetector(threshold).detect(level, border);
    Agreement a;
    a.ours = int(corners.size());
    a.theirs = int(ref.size());
    for (const auto& c : corners) {
        auto it = ref.find({c.x, c.y});
        if (it == ref.end()) continue;
        ++a.common;
        a.score_mismatch += it->second != c.score;
    }
    return a;
}

void check_frames(const std::vector<std::string>& frames, int threshold, int levels) {
    const OrbExtractor ex(config_with({"pyramid.levels=" + std::to_string(levels)}));
    for (const auto& f : frames) {
        const auto pyr = ex.build_pyramid(read_gray(f));
        for (int k = 0; k < levels; ++k) {
            const Agreement a = compare_level(pyr[k], threshold, 31);
            BOOST_TEST_MESSAGE(f << " L" << k << " t=" << threshold << ": ours " << a.ours << ", OpenCV " << a.theirs
                                 << ", common " << a.common << ", score mismatches " << a.score_mismatch);
            BOOST_TEST(a.theirs > 0);
            BOOST_TEST(a.common == a.ours, f << " L" << k << ": precision " << a.common << "/" << a.ours);
            BOOST_TEST(a.common == a.theirs, f << " L" << k << ": recall " << a.common << "/" << a.theirs);
            BOOST_TEST(a.score_mismatch == 0);
        }
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(threshold_20_two_levels) {
    deterministic_opencv();
    check_frames(validation_frames(), 20, 2);
}

BOOST_AUTO_TEST_CASE(other_thresholds_and_sizes) {
    deterministic_opencv();
    check_frames({tum_office_frames()[1]}, 7, 2);
    check_frames({tum_office_frames()[2]}, 40, 2);
    check_frames({"tests/data/oxford/graf/img1.png", "tests/data/oxford/boat/img1.png"}, 20, 3);
}

BOOST_AUTO_TEST_CASE(simd_opencv_agrees_too) {
    // OpenCV's optimised FAST (SIMD) is specified to give the same output: check it once.
    cv::setNumThreads(1);
    cv::setUseOptimized(true);
    check_frames({fr1_desk_frames()[0]}, 20, 2);
    cv::setUseOptimized(false);
}
