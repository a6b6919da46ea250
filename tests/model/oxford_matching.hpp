// Matching quality under a known homography on the Oxford pairs, shared by the suites that
// measure it (test_opencv_matching: orbvp's parameters one by one; test_opencv_architectures:
// the bundled scenarios): detections in level-0 pixels, OpenCV's ORB configured as orbvp, and
// the cross-checked Hamming matches whose reprojection error is under 3 level-0 pixels.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <boost/test/unit_test.hpp>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/opencv_reference.hpp"

namespace orbvp::test {

inline Eigen::Matrix3d read_homography(const std::string& path) {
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

// OpenCV's ORB as orbvp is configured, keeping `n` features over `levels` levels.
inline Detections opencv_detect(const cv::Mat& img, int n, int levels = 2) {
    std::vector<cv::KeyPoint> kps;
    Detections d;
    project_orb(n, levels)->detectAndCompute(img, cv::noArray(), kps, d.desc);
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

__attribute__((target("popcnt"))) inline void nearest_popcnt(const Packed& a, const Packed& b, std::vector<int>& rb,
                                                             std::vector<int>& cb) {
    nearest(a, b, rb, cb);
}
inline void nearest_generic(const Packed& a, const Packed& b, std::vector<int>& rb, std::vector<int>& cb) {
    nearest(a, b, rb, cb);
}

inline Packed packed(const cv::Mat& desc) {
    Packed v(desc.rows);
    for (int r = 0; r < desc.rows; ++r) std::memcpy(v[r].data(), desc.ptr(r), 32);
    return v;
}

// Cross-checked matches, as cv::BFMatcher(NORM_HAMMING, crossCheck=true) defines them: i's
// nearest is j and j's nearest is i (OpenCV's matcher is 40 s on boat in one thread; this is 1 s).
inline std::vector<cv::DMatch> cross_checked(const cv::Mat& da, const cv::Mat& db) {
    const auto a = packed(da), b = packed(db);
    std::vector<int> row_best(a.size(), -1), col_best(b.size(), -1);
    if (__builtin_cpu_supports("popcnt")) nearest_popcnt(a, b, row_best, col_best);
    else nearest_generic(a, b, row_best, col_best);
    std::vector<cv::DMatch> m;
    for (int i = 0; i < int(a.size()); ++i)
        if (row_best[i] >= 0 && col_best[row_best[i]] == i) m.emplace_back(i, row_best[i], 0.f);
    return m;
}

inline int correct_matches(const Detections& a, const Detections& b, const Eigen::Matrix3d& h) {
    int ok = 0;
    for (const auto& mm : cross_checked(a.desc, b.desc)) {
        const cv::Point2f p = a.pts[mm.queryIdx], q = b.pts[mm.trainIdx];
        const Eigen::Vector3d x = h * Eigen::Vector3d(p.x, p.y, 1.0);
        ok += std::hypot(x(0) / x(2) - q.x, x(1) / x(2) - q.y) < 3.0;
    }
    return ok;
}

// The features of the reference model's result `r`, in level-0 pixels.
inline Detections orbvp_detections(const OrbExtractor& ex, const ExtractResult& r) {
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

}  // namespace orbvp::test
