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
#include <Eigen/Dense>
#include <cstring>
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

// `selection`: features.selection's keys; none keeps every corner (nothing dropped).
Detections orbvp_detect(const cv::Mat& img, const std::vector<std::string>& selection) {
    std::vector<std::string> sets = {"features.max_per_level=1000000"};
    sets.insert(sets.end(), selection.begin(), selection.end());
    const OrbExtractor ex(config_with(sets));
    const ExtractResult r = ex.extract(to_gray(img));
    if (selection.empty() || selection == std::vector<std::string>{"descriptor.rotation=rs_brief"})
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

// Brute-force Hamming distance of every pair, one pass, keeping the first (lowest-index) nearest
// neighbour of each row and each column.
using Packed = std::vector<std::array<std::uint64_t, 4>>;

inline __attribute__((always_inline)) void nearest(const Packed& a, const Packed& b, std::vector<int>& row_best,
                                                   std::vector<int>& col_best) {
    std::vector<int> col_dist(b.size(), 1 << 30), row_dist(a.size(), 1 << 30);
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto& x = a[i];
        for (std::size_t j = 0; j < b.size(); ++j) {
            const auto& y = b[j];
            const int d = __builtin_popcountll(x[0] ^ y[0]) + __builtin_popcountll(x[1] ^ y[1]) +
                          __builtin_popcountll(x[2] ^ y[2]) + __builtin_popcountll(x[3] ^ y[3]);
            if (d < row_dist[i]) row_dist[i] = d, row_best[i] = int(j);
            if (d < col_dist[j]) col_dist[j] = d, col_best[j] = int(i);
        }
    }
}

__attribute__((target("popcnt"))) void nearest_popcnt(const Packed& a, const Packed& b, std::vector<int>& rb,
                                                      std::vector<int>& cb) {
    nearest(a, b, rb, cb);
}
void nearest_generic(const Packed& a, const Packed& b, std::vector<int>& rb, std::vector<int>& cb) {
    nearest(a, b, rb, cb);
}

Packed packed(const cv::Mat& desc) {
    Packed v(desc.rows);
    for (int r = 0; r < desc.rows; ++r) std::memcpy(v[r].data(), desc.ptr(r), 32);
    return v;
}

// Cross-checked matches, as cv::BFMatcher(NORM_HAMMING, crossCheck=true) defines them: i's
// nearest is j and j's nearest is i (OpenCV's matcher is 40 s on boat in one thread; this is 1 s).
std::vector<cv::DMatch> cross_checked(const cv::Mat& da, const cv::Mat& db) {
    const auto a = packed(da), b = packed(db);
    std::vector<int> row_best(a.size(), -1), col_best(b.size(), -1);
    if (__builtin_cpu_supports("popcnt")) nearest_popcnt(a, b, row_best, col_best);
    else nearest_generic(a, b, row_best, col_best);
    std::vector<cv::DMatch> m;
    for (int i = 0; i < int(a.size()); ++i)
        if (row_best[i] >= 0 && col_best[row_best[i]] == i) m.emplace_back(i, row_best[i], 0.f);
    return m;
}

int correct_matches(const Detections& a, const Detections& b, const Eigen::Matrix3d& h) {
    int ok = 0;
    for (const auto& mm : cross_checked(a.desc, b.desc)) {
        const cv::Point2f p = a.pts[mm.queryIdx], q = b.pts[mm.trainIdx];
        const Eigen::Vector3d x = h * Eigen::Vector3d(p.x, p.y, 1.0);
        ok += std::hypot(x(0) / x(2) - q.x, x(1) / x(2) - q.y) < 3.0;
    }
    return ok;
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
