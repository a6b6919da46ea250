// Matching quality under a known homography (Oxford graf and boat, pairs 1->2 and 1->3):
// correct cross-checked Hamming matches (reprojection error < 3 level-0 pixels) of orbvp with
// default parameters (nothing dropped) against OpenCV's ORB configured alike with as many
// features as orbvp found. orbvp must reach at least 0.9 x OpenCV's count on every pair.
// Measured with the default pattern (descriptor.pattern_region=square): 1.005,
// 1.029, 0.962, 0.917; with pattern_region=disc: 0.940, 0.863, 0.878, 0.800. With a feature
// selection, against OpenCV keeping as many: top_n (500 a level) 1.000, 1.048, 0.989, 0.967;
// grid (2 per 32-pixel cell) 0.800, 0.830, 0.703, 0.533: it spends features on weak cells.
// descriptor.rotation = rs_brief: 0.837, 0.702, 0.716, 0.570 (its 256 bits are 8 base pairs
// turned 32 times, neighbours in a group nearly alike, and the angle is quantized to 11.25 deg).
#define BOOST_TEST_MODULE opencv_matching
#include <boost/test/unit_test.hpp>
#include "tests/model/oxford_matching.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

// `selection`: features.selection's keys; none keeps every corner (nothing dropped).
Detections orbvp_detect(const cv::Mat& img, const std::vector<std::string>& selection) {
    std::vector<std::string> sets = {"features.max_per_level=1000000"};
    sets.insert(sets.end(), selection.begin(), selection.end());
    const OrbExtractor ex(config_with(sets));
    const ExtractResult r = ex.extract(to_gray(img));
    if (selection.empty() || selection == std::vector<std::string>{"descriptor.rotation=rs_brief"})
        BOOST_REQUIRE_EQUAL(r.total_dropped(), 0);
    return orbvp_detections(ex, r);
}

void check_pair(const std::string& scene, int to, const std::vector<std::string>& selection = {},
                double at_least = 0.9) {
    deterministic_opencv();
    const std::string dir = "tests/data/oxford/" + scene + "/";
    const cv::Mat i1 = read_gray_mat(dir + "img1.png"), i2 = read_gray_mat(dir + "img" + std::to_string(to) + ".png");
    const Eigen::Matrix3d h = read_homography(dir + "H1to" + std::to_string(to) + "p");
    const Detections o1 = orbvp_detect(i1, selection), o2 = orbvp_detect(i2, selection);
    const Detections c1 = opencv_detect(i1, int(o1.pts.size())), c2 = opencv_detect(i2, int(o2.pts.size()));
    const int ours = correct_matches(o1, o2, h), theirs = correct_matches(c1, c2, h);
    const double ratio = double(ours) / theirs;
    BOOST_TEST_MESSAGE(scene << " 1->" << to << (selection.empty() ? "" : " " + selection[0]) << ": orbvp "
                             << o1.pts.size() << "/" << o2.pts.size() << " features, " << ours
                             << " correct matches; OpenCV " << c1.pts.size() << "/" << c2.pts.size() << " features, "
                             << theirs << " correct; ratio " << ratio);
    BOOST_TEST(theirs > 0);
    BOOST_TEST(ratio >= at_least, scene << " 1->" << to << ": orbvp/OpenCV correct matches " << ratio);
}

}  // namespace

BOOST_AUTO_TEST_CASE(cross_check_equals_bfmatcher) {
    // The fast matcher against OpenCV's on a subset: the same matches.
    const cv::Mat i1 = read_gray_mat("tests/data/oxford/graf/img1.png"),
                  i2 = read_gray_mat("tests/data/oxford/graf/img2.png");
    const Detections a = opencv_detect(i1, 1500), b = opencv_detect(i2, 1500);
    std::vector<cv::DMatch> ref;
    cv::BFMatcher(cv::NORM_HAMMING, true).match(a.desc, b.desc, ref);
    const auto mine = cross_checked(a.desc, b.desc);
    BOOST_REQUIRE_EQUAL(mine.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i)
        BOOST_TEST((mine[i].queryIdx == ref[i].queryIdx && mine[i].trainIdx == ref[i].trainIdx));
}

BOOST_AUTO_TEST_CASE(graf_1_2) { check_pair("graf", 2); }
BOOST_AUTO_TEST_CASE(graf_1_3) { check_pair("graf", 3); }
BOOST_AUTO_TEST_CASE(boat_1_2) { check_pair("boat", 2); }
BOOST_AUTO_TEST_CASE(boat_1_3) { check_pair("boat", 3); }

// features.selection: OpenCV's ORB keeps as many features as orbvp selected (by Harris score
// over its pyramid; orbvp by FAST score per level or per grid cell).
const std::vector<std::string> kTopN = {"features.selection=top_n"};
const std::vector<std::string> kGrid = {"features.selection=grid"};
const std::vector<std::string> kRsBrief = {"descriptor.rotation=rs_brief"};
BOOST_AUTO_TEST_CASE(top_n_graf_1_2) { check_pair("graf", 2, kTopN); }
BOOST_AUTO_TEST_CASE(top_n_graf_1_3) { check_pair("graf", 3, kTopN); }
BOOST_AUTO_TEST_CASE(top_n_boat_1_2) { check_pair("boat", 2, kTopN); }
BOOST_AUTO_TEST_CASE(top_n_boat_1_3) { check_pair("boat", 3, kTopN); }
BOOST_AUTO_TEST_CASE(grid_graf_1_2) { check_pair("graf", 2, kGrid, 0.5); }
BOOST_AUTO_TEST_CASE(grid_graf_1_3) { check_pair("graf", 3, kGrid, 0.5); }
BOOST_AUTO_TEST_CASE(grid_boat_1_2) { check_pair("boat", 2, kGrid, 0.5); }
BOOST_AUTO_TEST_CASE(grid_boat_1_3) { check_pair("boat", 3, kGrid, 0.5); }
// descriptor.rotation = rs_brief: every corner kept, as the steered rows above.
BOOST_AUTO_TEST_CASE(rs_brief_graf_1_2) { check_pair("graf", 2, kRsBrief, 0.5); }
BOOST_AUTO_TEST_CASE(rs_brief_graf_1_3) { check_pair("graf", 3, kRsBrief, 0.5); }
BOOST_AUTO_TEST_CASE(rs_brief_boat_1_2) { check_pair("boat", 2, kRsBrief, 0.5); }
BOOST_AUTO_TEST_CASE(rs_brief_boat_1_3) { check_pair("boat", 3, kRsBrief, 0.5); }
