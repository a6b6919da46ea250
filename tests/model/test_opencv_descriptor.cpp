// Steered BRIEF against OpenCV's ORB, bit for bit.
// 1. OpenCV's pattern is recovered through the public API alone: ORB::compute() on a noise
//    image with keypoints of angle 0 at known places gives, for every bit, a column of
//    comparisons I(A) < I(B) over the keypoints; the unique offset pair (A, B) in [-15, 15]^2
//    reproducing it (on our exact reproduction of ORB's blurred image) is bit i's pair.
// 2. With that pattern, OpenCV's angles and float rotation injected, describe() (polarity
//    OpenCv) on the reproduced blurred level must give ORB::detectAndCompute's descriptors for
//    every matched keypoint of real frames.
// 3. With our own fixed-point angles instead, the Hamming distance distribution is reported.
#define BOOST_TEST_MODULE opencv_descriptor
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/opencv_reference.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

constexpr int kNoiseSide = 400;

struct Recovery {
    BriefPattern pattern;
    std::vector<int> candidates_per_bit;  // pairs matching the first 64 keypoints
};

Recovery recover_opencv_pattern() {
    deterministic_opencv();
    cv::Mat noise(kNoiseSide, kNoiseSide, CV_8UC1);
    cv::RNG rng(0x0b5eed);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    // 256 keypoints on a 16 x 16 grid, 20 px apart, all far from the border (ORB keeps x >= 31).
    std::vector<cv::KeyPoint> kps;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) kps.emplace_back(cv::Point2f(45.f + 20 * i, 45.f + 20 * j), 31.f, 0.f, 0.f, 0);
    const std::size_t placed = kps.size();
    cv::Mat desc;
    project_orb(1000, 1)->compute(noise, kps, desc);
    BOOST_REQUIRE_EQUAL(kps.size(), placed);
    BOOST_REQUIRE_EQUAL(desc.cols, 32);
    const GrayImage blurred = opencv_orb_blur(to_gray(noise));
    const int n = int(kps.size());
    std::vector<int> kx(n), ky(n);
    for (int k = 0; k < n; ++k) kx[k] = cvRound(kps[k].pt.x), ky[k] = cvRound(kps[k].pt.y);

    // Values of every offset in [-15, 15]^2 around every keypoint.
    constexpr int side = 31, offsets = side * side;
    std::vector<int> val(std::size_t(offsets) * n);
    for (int o = 0; o < offsets; ++o)
        for (int k = 0; k < n; ++k)
            val[std::size_t(o) * n + k] = blurred.at(kx[k] + o % side - 15, ky[k] + o / side - 15);
    auto mask64 = [&](int a, int b) {
        std::uint64_t m = 0;
        const int* va = &val[std::size_t(a) * n];
        const int* vb = &val[std::size_t(b) * n];
        for (int k = 0; k < 64; ++k) m |= std::uint64_t(va[k] < vb[k]) << k;
        return m;
    };
    // Bit columns of OpenCV's descriptors.
    std::unordered_map<std::uint64_t, std::vector<int>> wanted;  // 64-keypoint mask -> bits
    std::vector<std::vector<bool>> column(256, std::vector<bool>(n));
    for (int bit = 0; bit < 256; ++bit) {
        std::uint64_t m = 0;
        for (int k = 0; k < n; ++k) {
            column[bit][k] = (desc.at<std::uint8_t>(k, bit / 8) >> (bit % 8)) & 1;
            if (k < 64) m |= std::uint64_t(column[bit][k]) << k;
        }
        wanted[m].push_back(bit);
    }
    Recovery rec;
    rec.pattern.assign(256, PointPair{0, 0, 0, 0});
    std::vector<std::vector<std::pair<int, int>>> cand(256);
    for (int a = 0; a < offsets; ++a)
        for (int b = 0; b < offsets; ++b) {
            if (a == b) continue;
            auto it = wanted.find(mask64(a, b));
            if (it == wanted.end()) continue;
            for (int bit : it->second) cand[bit].push_back({a, b});
        }
    rec.candidates_per_bit.resize(256);
    for (int bit = 0; bit < 256; ++bit) {
        rec.candidates_per_bit[bit] = int(cand[bit].size());
        std::vector<std::pair<int, int>> exact;
        for (auto [a, b] : cand[bit]) {
            bool ok = true;
            for (int k = 0; k < n && ok; ++k)
                ok = (val[std::size_t(a) * n + k] < val[std::size_t(b) * n + k]) == column[bit][k];
            if (ok) exact.push_back({a, b});
        }
        BOOST_TEST_REQUIRE(exact.size() == 1u, "bit " << bit << ": " << exact.size() << " offset pairs fit");
        const auto [a, b] = exact[0];
        rec.pattern[bit] = {a % side - 15, a / side - 15, b % side - 15, b / side - 15};
    }
    return rec;
}

const Recovery& recovered() {
    static const Recovery r = recover_opencv_pattern();
    return r;
}

std::string write_pattern(const BriefPattern& p) {
    const auto path =
        std::filesystem::temp_directory_path() / ("orbvp_opencv_pattern_" + std::to_string(::getpid()) + ".txt");
    std::ofstream out(path);
    out << "# OpenCV ORB bit_pattern_31_, recovered through ORB::compute\n";
    for (const auto& q : p) out << q.x1 << ' ' << q.y1 << ' ' << q.x2 << ' ' << q.y2 << '\n';
    return path.string();
}

struct Distribution {
    std::vector<int> d;
    void add(int v) { d.push_back(v); }
    double mean() const {
        double s = 0;
        for (int v : d) s += v;
        return d.empty() ? 0 : s / d.size();
    }
    int percentile(double q) {
        std::sort(d.begin(), d.end());
        return d.empty() ? 0 : d[std::min(d.size() - 1, std::size_t(q * d.size()))];
    }
    int max() const { return d.empty() ? 0 : *std::max_element(d.begin(), d.end()); }
    int zeros() const { return int(std::count(d.begin(), d.end(), 0)); }
};

}  // namespace

BOOST_AUTO_TEST_CASE(pattern_recovered_uniquely) {
    const Recovery& r = recovered();
    int worst_candidates = 0;
    for (int c : r.candidates_per_bit) worst_candidates = std::max(worst_candidates, c);
    BOOST_TEST_MESSAGE("every bit's pair unique; at most " << worst_candidates
                                                           << " candidate pairs fitted the first 64 keypoints");
    // What OpenCV's orb.cpp lists (bit_pattern_31_): first and last rows, and the extent.
    BOOST_TEST(r.pattern.front().x1 == 8);
    BOOST_TEST(r.pattern.front().y1 == -3);
    BOOST_TEST(r.pattern.front().x2 == 9);
    BOOST_TEST(r.pattern.front().y2 == 5);
    BOOST_TEST(r.pattern.back().x1 == -1);
    BOOST_TEST(r.pattern.back().y1 == -6);
    BOOST_TEST(r.pattern.back().x2 == 0);
    BOOST_TEST(r.pattern.back().y2 == -11);
    for (const auto& q : r.pattern)
        for (int c : {q.x1, q.y1, q.x2, q.y2}) BOOST_TEST((c >= -13 && c <= 12));
}

BOOST_AUTO_TEST_CASE(recovered_pattern_round_trips_through_load_pattern) {
    const std::string path = write_pattern(recovered().pattern);
    const BriefPattern loaded = load_pattern(path);
    std::filesystem::remove(path);
    BOOST_REQUIRE_EQUAL(loaded.size(), 256u);
    for (int i = 0; i < 256; ++i) {
        const auto &a = loaded[i], &b = recovered().pattern[i];
        BOOST_TEST((a.x1 == b.x1 && a.y1 == b.y1 && a.x2 == b.x2 && a.y2 == b.y2), "pair " << i);
    }
}

BOOST_AUTO_TEST_CASE(descriptors_bit_identical_with_opencv_angles) {
    deterministic_opencv();
    const std::string path = write_pattern(recovered().pattern);
    const BriefPattern pattern = load_pattern(path);
    std::filesystem::remove(path);
    // Our fixed-point angles, lossless and the paper's N=8, on the same pattern and blur.
    std::vector<std::pair<int, OrbExtractor>> ours;
    for (int wl : {20, 8})
        ours.emplace_back(wl, OrbExtractor(config_with({"orientation.word_length=" + std::to_string(wl)})));
    Distribution own[2];
    int matched = 0, identical = 0;
    for (const auto& f : validation_frames()) {
        const cv::Mat frame = read_gray_mat(f);
        const ExtractResult r20 = ours[0].second.extract(to_gray(frame)), r8 = ours[1].second.extract(to_gray(frame));
        std::vector<cv::KeyPoint> kps;
        cv::Mat desc;
        project_orb(r20.total_features())->detectAndCompute(frame, cv::noArray(), kps, desc);
        const OrbKeypointMap ref = orb_keypoints(kps);
        for (std::size_t lv = 0; lv < r20.levels.size(); ++lv) {
            const GrayImage blurred = opencv_orb_blur(r20.levels[lv].image);
            const auto& f20 = r20.levels[lv].features;
            const auto& f8 = r8.levels[lv].features;
            BOOST_REQUIRE_EQUAL(f20.size(), f8.size());
            for (std::size_t i = 0; i < f20.size(); ++i) {
                auto it = ref.find({f20[i].level, f20[i].x, f20[i].y});
                if (it == ref.end()) continue;
                ++matched;
                const std::uint8_t* theirs = desc.ptr<std::uint8_t>(it->second.index);
                const Descriptor injected = describe(blurred, f20[i].x, f20[i].y,
                                                     opencv_rotate(pattern, it->second.angle), BitPolarity::OpenCv);
                const int d = hamming(injected.data(), theirs);
                identical += d == 0;
                BOOST_TEST(d == 0,
                           f << " L" << lv << " (" << f20[i].x << "," << f20[i].y << "): " << d << " bits differ");
                const Feature* fs[2] = {&f20[i], &f8[i]};
                for (int w = 0; w < 2; ++w) {
                    const RotatedPattern pts =
                        rotate_pattern(pattern, {fs[w]->sin_q, fs[w]->cos_q}, 14, RotationSense::Steer);
                    const Descriptor mine = describe(blurred, fs[w]->x, fs[w]->y, pts, BitPolarity::OpenCv);
                    own[w].add(hamming(mine.data(), theirs));
                }
            }
        }
    }
    BOOST_TEST_MESSAGE("OpenCV angles injected: " << identical << " of " << matched
                                                  << " matched keypoints' descriptors bit-identical");
    BOOST_TEST(matched > 5000);
    BOOST_TEST(identical == matched);
    for (int w = 0; w < 2; ++w) {
        BOOST_TEST_MESSAGE("own fixed-point angles, word_length "
                           << (w ? 8 : 20) << ": Hamming distance to OpenCV mean " << own[w].mean() << ", identical "
                           << own[w].zeros() << "/" << own[w].d.size() << ", p99 " << own[w].percentile(0.99)
                           << ", max " << own[w].max());
    }
    // A few cvRound flips of rotated points per descriptor at most (measured 0.024 and 0.73).
    BOOST_TEST(own[0].mean() < 0.1);
    BOOST_TEST(own[1].mean() < 1.5);
    for (int w = 0; w < 2; ++w) {
        BOOST_TEST(own[w].max() < 32);
    }
}
