// Feature detection block: FAST-9/16 segment test, OpenCV's corner score, 3x3 NMS (strictly
// greater), the border rule and the activity counters. Against OpenCV on real frames:
// test_opencv_fast.
#define BOOST_TEST_MODULE fast
#include <boost/test/unit_test.hpp>

#include "modules/feature_detection/fast_kernel.hpp"
#include "modules/feature_detection/fast_score_queue.hpp"
#include "tests/model/test_support.hpp"

using namespace orbvp;

namespace {

// The 16-pixel Bresenham ring of radius 3, in order round the circle.
constexpr int kRing[16][2] = {{0, 3},  {1, 3},   {2, 2},   {3, 1},   {3, 0},  {3, -1}, {2, -2}, {1, -3},
                              {0, -3}, {-1, -3}, {-2, -2}, {-3, -1}, {-3, 0}, {-3, 1}, {-2, 2}, {-1, 3}};

GrayImage ring_image(int centre, int background, int arc_value, int arc_start, int arc_len) {
    GrayImage img(41, 41, std::uint8_t(background));
    img.at(20, 20) = std::uint8_t(centre);
    for (int k = 0; k < arc_len; ++k) {
        const auto& o = kRing[(arc_start + k) % 16];
        img.at(20 + o[0], 20 + o[1]) = std::uint8_t(arc_value);
    }
    return img;
}

// Score of the centre pixel (20, 20), 0 when it is no corner (arc pixels may be corners too).
int centre_score(const GrayImage& img, int threshold) {
    std::vector<int> row(img.width);
    FastDetector(threshold).score_row(img, 20, row.data());
    return row[20];
}

}  // namespace

BOOST_AUTO_TEST_CASE(single_bright_pixel) {
    GrayImage img(41, 41, 0);
    img.at(20, 20) = 255;
    FastActivity act;
    const auto c = FastDetector(20).detect(img, 10, &act);
    BOOST_REQUIRE_EQUAL(c.size(), 1u);
    BOOST_TEST(c[0].x == 20);
    BOOST_TEST(c[0].y == 20);
    BOOST_TEST(c[0].score == 254);  // largest t with 255 > t
    BOOST_TEST(act.corners == 1u);
    BOOST_TEST(act.pixels_tested == 23u * 35u);  // lines 9..31 scored, 41-6 centres each
    BOOST_TEST(act.full_tests >= 1u);
}

BOOST_AUTO_TEST_CASE(threshold_is_strict) {
    // Centre 100 in a flat 120: a difference of exactly 20 on all 16 ring pixels.
    GrayImage img(41, 41, 120);
    img.at(20, 20) = 100;
    BOOST_TEST(FastDetector(20).detect(img, 10).empty());
    const auto c = FastDetector(19).detect(img, 10);
    BOOST_REQUIRE_EQUAL(c.size(), 1u);
    BOOST_TEST(c[0].score == 19);
}

BOOST_AUTO_TEST_CASE(nine_contiguous_needed) {
    for (int start : {0, 5, 11, 15}) {  // arcs that wrap round the ring too
        BOOST_TEST(centre_score(ring_image(50, 50, 100, start, 9), 20) == 49);
        BOOST_TEST(centre_score(ring_image(50, 50, 100, start, 8), 20) == 0);
        // a darker arc: the same rule
        BOOST_TEST(centre_score(ring_image(150, 150, 100, start, 9), 20) == 49);
        BOOST_TEST(centre_score(ring_image(150, 150, 100, start, 8), 20) == 0);
    }
}

BOOST_AUTO_TEST_CASE(score_is_largest_passing_threshold) {
    // Arc of 12 with differences 30..41: the best 9-arc's weakest pixel decides.
    GrayImage img(41, 41, 60);
    img.at(20, 20) = 60;
    for (int k = 0; k < 12; ++k) img.at(20 + kRing[k][0], 20 + kRing[k][1]) = std::uint8_t(90 + k);
    BOOST_TEST(centre_score(img, 10) == 32);  // arc k = 3..11 has min difference 33: passes for t <= 32
    int ofs[25];
    for (int k = 0; k < 25; ++k) ofs[k] = kRing[k % 16][0] + kRing[k % 16][1] * img.width;
    BOOST_TEST(FastDetector::corner_score(img.row(20) + 20, ofs, 10) == 32);
    BOOST_TEST(centre_score(img, 32) == 32);  // the score does not depend on the threshold
    BOOST_TEST(centre_score(img, 33) == 0);
}

BOOST_AUTO_TEST_CASE(nms_strictly_greater) {
    GrayImage img(41, 41, 0);
    img.at(20, 20) = 255;
    img.at(21, 20) = 255;  // equal neighbours: neither survives
    BOOST_TEST(FastDetector(20).detect(img, 10).empty());
    img.at(21, 20) = 200;  // 254 vs 199: the brighter one survives
    const auto c = FastDetector(20).detect(img, 10);
    BOOST_REQUIRE_EQUAL(c.size(), 1u);
    BOOST_TEST(c[0].x == 20);
    BOOST_TEST(c[0].score == 254);
    std::vector<int> row(41, 0);
    FastDetector(20).score_row(img, 20, row.data());
    BOOST_TEST(row[20] == 254);
    BOOST_TEST(row[21] == 199);
    BOOST_TEST(row[19] == 0);
}

BOOST_AUTO_TEST_CASE(border_rule) {
    // 31 <= x < W - 31: in a 100-wide image x = 31 and 68 are kept, 30 and 69 are not.
    for (auto [x, kept] : {std::pair{30, false}, std::pair{31, true}, std::pair{68, true}, std::pair{69, false}}) {
        GrayImage img(100, 100, 0);
        img.at(x, 50) = 255;
        img.at(50, x) = 255;
        const auto c = FastDetector(20).detect(img, 31);
        BOOST_TEST(c.size() == (kept ? 2u : 0u), "x = " << x);  // the probes (x, 50) and (50, x)
    }
}

BOOST_AUTO_TEST_CASE(raster_order_and_flat_image) {
    BOOST_TEST(FastDetector(20).detect(GrayImage(64, 64, 77), 3).empty());
    GrayImage img(64, 64, 0);
    img.at(40, 10) = 255;
    img.at(10, 40) = 255;
    img.at(50, 40) = 255;
    const auto c = FastDetector(20).detect(img, 4);
    BOOST_REQUIRE_EQUAL(c.size(), 3u);
    BOOST_TEST((c[0].x == 40 && c[0].y == 10));
    BOOST_TEST((c[1].x == 10 && c[1].y == 40));
    BOOST_TEST((c[2].x == 50 && c[2].y == 40));
}

BOOST_AUTO_TEST_CASE(threshold_clamped) {
    BOOST_TEST(FastDetector(-5).threshold() == 0);
    BOOST_TEST(FastDetector(300).threshold() == 255);
}

BOOST_AUTO_TEST_CASE(activity_counters_on_a_real_frame) {
    // The SIMD pre-filter of score_line must leave the counters of the scalar test unchanged
    // (values from the foundation's scalar kernel).
    const GrayImage img = orbvp::test::read_gray("scenarios/frames/tum_fr3_office/1341847980.722988.png");
    FastActivity act;
    const auto c = FastDetector(20).detect(img, 31, &act);
    BOOST_TEST(c.size() == 1101u);
    BOOST_TEST(act.pixels_tested == 266280u);
    BOOST_TEST(act.full_tests == 10266u);
    BOOST_TEST(act.corners == 5671u);
    FastActivity a7;
    BOOST_TEST(FastDetector(7).detect(img, 31, &a7).size() == 2424u);
    BOOST_TEST(a7.full_tests == 28393u);
    BOOST_TEST(a7.corners == 15461u);
}

namespace {

// The segment test and score by their definitions, one pixel at a time: nine contiguous ring
// pixels all brighter than v + t or all darker than v - t; the score is the largest t for which
// that holds. The kernel's vector paths must give exactly these scores.
int reference_score(const GrayImage& img, int x, int y, int t) {
    int d[16];
    for (int k = 0; k < 16; ++k) d[k] = img.at(x, y) - img.at(x + kRing[k][0], y + kRing[k][1]);
    auto passes = [&](int th) {
        for (int k = 0; k < 16; ++k) {
            bool dark = true, bright = true;
            for (int j = 0; j < 9; ++j) {
                dark = dark && d[(k + j) % 16] > th;
                bright = bright && d[(k + j) % 16] < -th;
            }
            if (dark || bright) return true;
        }
        return false;
    };
    if (!passes(t)) return 0;
    while (passes(t + 1)) ++t;
    return t;
}

}  // namespace

BOOST_AUTO_TEST_CASE(scores_equal_the_definition) {
    // A real frame (its 640 - 6 centres a line: 39 blocks of 16 and a scalar tail) and noise
    // with flat patches (so both polarities and saturated v +- t occur), at thresholds from 0 up.
    GrayImage noise(77, 60);
    std::uint32_t s = 12345;
    for (int y = 0; y < noise.height; ++y)
        for (int x = 0; x < noise.width; ++x) {
            s = s * 1664525u + 1013904223u;
            noise.at(x, y) = (x / 8 + y / 8) % 3 == 0 ? std::uint8_t(x < 40 ? 0 : 255) : std::uint8_t(s >> 24);
        }
    const GrayImage frame = orbvp::test::read_gray("scenarios/frames/tum_fr3_office/1341847980.722988.png");
    const GrayImage* images[] = {&noise, &frame};
    for (const GrayImage* img : images)
        for (int t : {0, 7, 20, 90, 255}) {
            std::vector<int> row(img->width);
            int mismatches = 0, corners = 0;
            for (int y = 3; y < img->height - 3; y += img == &frame ? 7 : 1) {
                FastDetector(t).score_row(*img, y, row.data());
                for (int x = 0; x < img->width; ++x) {
                    const int want = x < 3 || x >= img->width - 3 ? 0 : reference_score(*img, x, y, t);
                    mismatches += row[x] != want;
                    corners += want > 0;
                }
            }
            BOOST_TEST(mismatches == 0, "width " << img->width << ", t = " << t);
            if (t <= 20) BOOST_TEST(corners > 0);  // the comparison saw corners
        }
}

// fast.score_per_cycle: the scorer behind a queue stalls a row only where its candidates cluster.
namespace {

// A flat 160 x 64 image; with `band`, rows 24..39 carry deterministic noise in columns 40..119
// (a dense textured band: most of its pixels pass the segment test).
GrayImage band_image(bool band) {
    GrayImage img(160, 64, 128);
    std::uint32_t s = 12345;
    if (band)
        for (int y = 24; y < 40; ++y)
            for (int x = 40; x < 120; ++x) {
                s = s * 1664525u + 1013904223u;
                img.at(x, y) = std::uint8_t(s >> 24);
            }
    return img;
}

// Per row of `img` (FAST scores at `threshold`), the stall cycles of a scorer of `rate`
// candidates a cycle behind a queue of `depth`, one pixel a clock; and each row's candidates.
struct RowStalls {
    std::vector<std::uint64_t> stall, candidates;
    std::uint64_t total() const {
        std::uint64_t n = 0;
        for (auto v : stall) n += v;
        return n;
    }
};
RowStalls row_stalls(const GrayImage& img, double rate, int depth, int threshold = 20) {
    const FastDetector fast(threshold);
    FastScoreQueue q(rate, depth);
    RowStalls r;
    std::vector<int> scores(std::size_t(img.width));
    for (int y = 0; y < img.height; ++y) {
        fast.score_row(img, y, scores.data());
        r.stall.push_back(q.row_stall_cycles(scores.data(), img.width, 1.0));
        r.candidates.push_back(q.last_candidates());
    }
    return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(score_queue_stalls_only_the_textured_band) {
    BOOST_TEST(row_stalls(band_image(false), 0.125, 4).total() == 0u);
    // A candidate every 8 cycles: each band row's 15-54 candidates in 80 pixels overflow the queue.
    const RowStalls band = row_stalls(band_image(true), 0.125, 4);
    for (int y = 0; y < 64; ++y) {
        const std::size_t i = std::size_t(y);
        if (y < 24 || y >= 40) {
            BOOST_TEST(band.candidates[i] == 0u, "row " << y);
            BOOST_TEST(band.stall[i] == 0u, "row " << y);
        } else {
            BOOST_TEST(band.candidates[i] >= 15u, "row " << y);
            BOOST_TEST(band.stall[i] > 0u, "row " << y);
        }
    }
}

BOOST_AUTO_TEST_CASE(score_queue_monotone_in_rate_and_depth) {
    const GrayImage img = band_image(true);
    std::uint64_t before = ~0ull;
    for (double rate : {0.125, 0.25, 0.5, 0.75, 1.0, 2.0}) {
        const std::uint64_t s = row_stalls(img, rate, 4).total();
        BOOST_TEST(s <= before, "rate " << rate);
        before = s;
    }
    // A candidate a cycle keeps up with a pixel a clock: today's stream, whatever the queue.
    BOOST_TEST(row_stalls(img, 1.0, 1).total() == 0u);
    BOOST_TEST(row_stalls(img, 0.5, 1).total() > 0u);
    std::uint64_t prev = ~0ull;
    for (int depth : {1, 2, 4, 16, 64}) {
        const std::uint64_t s = row_stalls(img, 0.5, depth).total();
        BOOST_TEST(s <= prev, "depth " << depth);
        prev = s;
    }
}

BOOST_AUTO_TEST_CASE(score_queue_on_a_real_frame_follows_the_corners) {
    const GrayImage img = orbvp::test::read_gray("scenarios/frames/tum_fr3_office/1341847980.722988.png");
    const RowStalls r = row_stalls(img, 0.25, 4);
    std::uint64_t stalled = 0, stalled_candidates = 0, all_candidates = 0;
    for (std::size_t y = 0; y < r.stall.size(); ++y) {
        all_candidates += r.candidates[y];
        if (r.candidates[y] == 0) BOOST_TEST(r.stall[y] == 0u, "row " << y);
        if (r.stall[y] > 0) ++stalled, stalled_candidates += r.candidates[y];
    }
    BOOST_TEST(all_candidates >= 5671u);  // at least the corners of the rows detect() scores (above)
    BOOST_TEST(stalled > 0u);
    BOOST_TEST(stalled < r.stall.size() / 2);  // only some rows: where the corners are
    // A stalled row has more candidates than the frame's average row.
    BOOST_TEST(double(stalled_candidates) / double(stalled) > 1.5 * double(all_candidates) / double(r.stall.size()));
}
