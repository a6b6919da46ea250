// Which descriptor.rotation keeps descriptors invariant to image rotation, with the angle
// theta = atan2(m01, m10): rotate a real frame by exactly 90 degrees (cv::rotate, no
// interpolation), extract both, pair keypoints by their mapped positions and compare the pairs'
// descriptors. `steer` (x' = x cos - y sin, y' = x sin + y cos) must give near-zero distances,
// `paper` (eq. 4 literally) distances like unrelated descriptors (about 128 of 256).
#define BOOST_TEST_MODULE opencv_rotation
#include <boost/test/unit_test.hpp>
#include <map>
#include <opencv2/core.hpp>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/test_support.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

struct RotationResult {
    int pairs = 0;
    double mean = 0;
    double invariant_fraction = 0;  // pairs with distance <= 16
};

RotationResult rotated_distances(const std::string& rotation, const std::string& frame_path) {
    const OrbExtractor ex(config_with({"descriptor.rotation=" + rotation}));
    const cv::Mat frame = read_gray_mat(frame_path);
    cv::Mat turned;
    cv::rotate(frame, turned, cv::ROTATE_90_CLOCKWISE);  // (x, y) -> (H-1-y, x)
    const ExtractResult a = ex.extract(to_gray(frame)), b = ex.extract(to_gray(turned));
    RotationResult res;
    int small = 0;
    double sum = 0;
    for (std::size_t lv = 0; lv < a.levels.size(); ++lv) {
        std::map<std::pair<int, int>, const Feature*> in_b;
        for (const auto& f : b.levels[lv].features) in_b[{f.x, f.y}] = &f;
        const int h = a.levels[lv].image.height;
        BOOST_REQUIRE_EQUAL(b.levels[lv].image.width, h);
        for (const auto& f : a.levels[lv].features) {
            auto it = in_b.find({h - 1 - f.y, f.x});
            if (it == in_b.end()) continue;
            const int d = hamming(f.descriptor.data(), it->second->descriptor.data());
            ++res.pairs;
            sum += d;
            small += d <= 16;
        }
    }
    res.mean = res.pairs ? sum / res.pairs : 0;
    res.invariant_fraction = res.pairs ? double(small) / res.pairs : 0;
    BOOST_TEST_MESSAGE(frame_path << " rotated 90 deg, descriptor.rotation=" << rotation << ": " << res.pairs
                                  << " keypoint pairs, mean Hamming " << res.mean << ", "
                                  << 100 * res.invariant_fraction << " % within 16 bits");
    return res;
}

}  // namespace

BOOST_AUTO_TEST_CASE(rs_brief_is_rotation_invariant) {
    // A quarter turn is 8 of its 32 bins and exact on the pixel grid: the bits rotate by 8.
    for (const auto& f : {tum_office_frames()[0], fr1_desk_frames()[1]}) {
        const RotationResult rs = rotated_distances("rs_brief", f);
        BOOST_TEST(rs.pairs > 500);
        BOOST_TEST(rs.mean < 0.1);
        BOOST_TEST(rs.invariant_fraction > 0.99);
    }
}

BOOST_AUTO_TEST_CASE(steer_is_rotation_invariant_paper_is_not) {
    for (const auto& f : {tum_office_frames()[0], fr1_desk_frames()[1]}) {
        const RotationResult steer = rotated_distances("steer", f);
        const RotationResult paper = rotated_distances("paper", f);
        BOOST_TEST(steer.pairs > 500);
        BOOST_TEST(paper.pairs == steer.pairs);  // detection does not depend on the rotation sense
        BOOST_TEST(steer.mean < 0.1);            // measured 0 and 0.0004: fixed-point rounding flips only
        BOOST_TEST(steer.invariant_fraction > 0.99);
        BOOST_TEST(paper.mean > 100.0);  // measured 156 and 152: the pattern is turned by 180 deg relative
        BOOST_TEST(paper.mean > 20 * steer.mean);
    }
}
