// Matching quality under a known homography (Oxford graf and boat, pairs 1->2 and 1->3):
// correct cross-checked Hamming matches (reprojection error < 3 level-0 pixels) of orbvp with
// default parameters (nothing dropped) against OpenCV's ORB configured alike with as many
// features as orbvp found. orbvp must reach at least 0.9 x OpenCV's count on every pair.
#define BOOST_TEST_MODULE opencv_matching
#include <boost/test/unit_test.hpp>
#include <Eigen/Dense>
#include <fstream>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/opencv_reference.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

Eigen::Matrix3d read_homography(const std::string& path) {
    std::ifstream in(path);
    BOOST_REQUIRE_MESSAGE(in, path << ": cannot open");
    Eigen::Matrix3d h;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) in >> h(r, c);
    BOOST_REQUIRE_MESSAGE(in, path << ": expected 9 numbers");
    return h;
}

struct Detections {
    std::vector<cv::Point2f> pts;  // level-0 pixels
    cv::Mat desc;                  // CV_8U, 32 columns
};

Detections orbvp_detect(const cv::Mat& img) {
    const OrbExtractor ex(config_with({"features.max_per_level=1000000"}));
    const ExtractResult r = ex.extract(to_gray(img));
    BOOST_REQUIRE_EQUAL(r.total_dropped(), 0);
    Detections d;
    d.desc.create(r.total_features(), 32, CV_8U);
    int row = 0;
    for (std::size_t k = 0; k < r.levels.size(); ++k) {
        const double s = ex.to_level0(int(k), 1);
        for (const auto& f : r.levels[k].features) {
            d.pts.emplace_back(float(f.x * s), float(f.y * s));
            std::copy(f.descriptor.begin(), f.descriptor.end(), d.desc.ptr<std::uint8_t>(row++));
        }
    }
    return d;
}

Detections opencv_detect(const cv::Mat& img, int n) {
    std::vector<cv::KeyPoint> kps;
    Detections d;
    project_orb(n)->detectAndCompute(img, cv::noArray(), kps, d.desc);
    for (const auto& k : kps) d.pts.push_back(k.pt);
    return d;
}

int correct_matches(const Detections& a, const Detections& b, const Eigen::Matrix3d& h) {
    std::vector<cv::DMatch> m;
    cv::BFMatcher(cv::NORM_HAMMING, true).match(a.desc, b.desc, m);
    int ok = 0;
    for (const auto& mm : m) {
        const cv::Point2f p = a.pts[mm.queryIdx], q = b.pts[mm.trainIdx];
        const Eigen::Vector3d x = h * Eigen::Vector3d(p.x, p.y, 1.0);
        ok += std::hypot(x(0) / x(2) - q.x, x(1) / x(2) - q.y) < 3.0;
    }
    return ok;
}

void check_pair(const std::string& scene, int to) {
    // A quality comparison, not a bit-exact one: OpenCV's optimised paths are allowed here (its
    // SIMD Hamming matcher is 10x faster than the scalar one); still single-threaded.
    deterministic_opencv();
    cv::setUseOptimized(true);
    const std::string dir = "tests/data/oxford/" + scene + "/";
    const cv::Mat i1 = read_gray_mat(dir + "img1.png"), i2 = read_gray_mat(dir + "img" + std::to_string(to) + ".png");
    const Eigen::Matrix3d h = read_homography(dir + "H1to" + std::to_string(to) + "p");
    const Detections o1 = orbvp_detect(i1), o2 = orbvp_detect(i2);
    const Detections c1 = opencv_detect(i1, int(o1.pts.size())), c2 = opencv_detect(i2, int(o2.pts.size()));
    const int ours = correct_matches(o1, o2, h), theirs = correct_matches(c1, c2, h);
    const double ratio = double(ours) / theirs;
    BOOST_TEST_MESSAGE(scene << " 1->" << to << ": orbvp " << o1.pts.size() << "/" << o2.pts.size() << " features, "
                             << ours << " correct matches; OpenCV " << c1.pts.size() << "/" << c2.pts.size()
                             << " features, " << theirs << " correct; ratio " << ratio);
    BOOST_TEST(theirs > 0);
    BOOST_TEST(ratio >= 0.9, scene << " 1->" << to << ": orbvp/OpenCV correct matches " << ratio);
}

}  // namespace

BOOST_AUTO_TEST_CASE(graf_1_2) { check_pair("graf", 2); }
BOOST_AUTO_TEST_CASE(graf_1_3) { check_pair("graf", 3); }
BOOST_AUTO_TEST_CASE(boat_1_2) { check_pair("boat", 2); }
BOOST_AUTO_TEST_CASE(boat_1_3) { check_pair("boat", 3); }
