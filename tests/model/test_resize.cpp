// Resize block: the bilinear taps of both rules, exact outputs on small images, the streaming
// interface and OpenCV's level-size rounding (bit-exactness on real frames: test_opencv_resize).
#define BOOST_TEST_MODULE resize
#include <boost/test/unit_test.hpp>

#include "modules/resize/resize_kernel.hpp"

using namespace orbvp;

namespace {

void check_tap(const ResizeTap& t, int i0, int i1, int w1) {
    BOOST_TEST(t.index0 == i0);
    BOOST_TEST(t.index1 == i1);
    BOOST_TEST(t.weight1 == w1);
}

}  // namespace

BOOST_AUTO_TEST_CASE(linear_exact_row_taps_480_to_400) {
    // scale 480/400 = 1.2: fval = 1.2 (dy + 0.5) - 0.5, weight = round(frac * 256).
    const BilinearResizer r(640, 480, 533, 400, ResizeRule::LinearExact, 1.2);
    BOOST_TEST(r.dst_width() == 533);
    BOOST_TEST(r.dst_height() == 400);
    check_tap(r.row_tap(0), 0, 1, 26);         // 0.1
    check_tap(r.row_tap(1), 1, 2, 77);         // 1.3
    check_tap(r.row_tap(2), 2, 3, 128);        // 2.5: round half to even of 128.0
    check_tap(r.row_tap(399), 478, 479, 230);  // 478.9
}

BOOST_AUTO_TEST_CASE(hardware_step_row_taps) {
    // One Q16 step of round(1.2 * 2^16) = 78643, start at step/2 - 0.5, weights truncated.
    const BilinearResizer r(640, 480, 533, 400, ResizeRule::HardwareStep, 1.2);
    check_tap(r.row_tap(0), 0, 1, 25);
    check_tap(r.row_tap(399), 478, 479, 230);  // pos 31385110 = 478.9 in Q16
}

BOOST_AUTO_TEST_CASE(linear_exact_column_weights_640_to_533) {
    // Horizontal scale 640/533 = 1.2007505 (not 1.2): dx 0 -> (0, w1 26), 1 -> (1, 77), 532 -> (638, 230).
    // Probe one column weight at a time with a single bright source column on a constant-row image.
    const BilinearResizer r(640, 480, 533, 400, ResizeRule::LinearExact, 1.2);
    auto out_for_column = [&](int col, int dx) {
        GrayImage src(640, 480, 0);
        for (int y = 0; y < 480; ++y) src.at(col, y) = 200;
        return int(r.resize(src).at(dx, 0));
    };
    // out = (256 * (w * 200) + 2^15) >> 16 for weight w of the bright column.
    auto expect = [](int w) { return (256 * w * 200 + 32768) >> 16; };
    BOOST_TEST(out_for_column(1, 0) == expect(26));
    BOOST_TEST(out_for_column(0, 0) == expect(256 - 26));
    BOOST_TEST(out_for_column(2, 1) == expect(77));
    BOOST_TEST(out_for_column(639, 532) == expect(230));
    BOOST_TEST(out_for_column(638, 532) == expect(26));
    BOOST_TEST(expect(26) == 20);
}

BOOST_AUTO_TEST_CASE(constant_image_stays_constant) {
    for (ResizeRule rule : {ResizeRule::LinearExact, ResizeRule::HardwareStep}) {
        const BilinearResizer r(101, 77, 84, 64, rule, 1.2);
        const GrayImage out = r.resize(GrayImage(101, 77, 173));
        BOOST_TEST(out.width == 84);
        BOOST_TEST(out.height == 64);
        for (auto p : out.pixels) BOOST_TEST_REQUIRE(int(p) == 173);
        const GrayImage white = r.resize(GrayImage(101, 77, 255));
        for (auto p : white.pixels) BOOST_TEST_REQUIRE(int(p) == 255);
    }
}

BOOST_AUTO_TEST_CASE(exact_two_by_two_mix) {
    // 4x4 -> 2x2 with scale 2: fval = 2 (d + 0.5) - 0.5 = 0.5, 2.5: every output is the mean of a
    // 2x2 block, (w 128, 128) on both axes: (sum*128*128 + 2^15) >> 16.
    GrayImage src(4, 4);
    const int v[16] = {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 255};
    for (int i = 0; i < 16; ++i) src.pixels[i] = std::uint8_t(v[i]);
    const GrayImage out = BilinearResizer(4, 4, 2, 2, ResizeRule::LinearExact, 2.0).resize(src);
    auto mean4 = [&](int a, int b, int c, int d) { return ((a + b + c + d) * 128 * 128 + 32768) >> 16; };
    BOOST_TEST(int(out.at(0, 0)) == mean4(0, 10, 40, 50));       // 25
    BOOST_TEST(int(out.at(1, 0)) == mean4(20, 30, 60, 70));      // 45
    BOOST_TEST(int(out.at(0, 1)) == mean4(80, 90, 120, 130));    // 105
    BOOST_TEST(int(out.at(1, 1)) == mean4(100, 110, 140, 255));  // 151.25 -> 151
    BOOST_TEST(int(out.at(1, 1)) == 151);
}

BOOST_AUTO_TEST_CASE(streaming_rows_equal_whole_image) {
    GrayImage src(97, 61);
    for (std::size_t i = 0; i < src.pixels.size(); ++i) src.pixels[i] = std::uint8_t((i * 7919u) >> 3);
    const BilinearResizer r(97, 61, 81, 51, ResizeRule::LinearExact, 1.2);
    const GrayImage whole = r.resize(src);
    std::vector<std::uint8_t> line(81);
    int needed = 0;
    for (int dy = 0; dy < 51; ++dy) {
        const ResizeTap& t = r.row_tap(dy);
        r.output_row(dy, src.row(t.index0), src.row(t.index1), line.data());
        BOOST_TEST_REQUIRE(std::equal(line.begin(), line.end(), whole.row(dy)));
        BOOST_TEST(r.source_lines_needed(dy) >= needed);  // the line buffer only moves forward
        needed = r.source_lines_needed(dy);
        BOOST_TEST(needed <= 61);
    }
}

BOOST_AUTO_TEST_CASE(pyramid_sizes_as_opencv) {
    const auto s = pyramid_sizes(640, 480, 4, 1.2);
    BOOST_REQUIRE_EQUAL(s.size(), 4u);
    BOOST_TEST(s[0].width == 640);
    BOOST_TEST(s[0].height == 480);
    BOOST_TEST(s[1].width == 533);
    BOOST_TEST(s[1].height == 400);
    BOOST_TEST(s[2].width == 444);
    BOOST_TEST(s[2].height == 333);
    BOOST_TEST(s[3].width == 370);
    BOOST_TEST(s[3].height == 278);
    const auto big = pyramid_sizes(4096, 4096, 2, 1.2);
    BOOST_TEST(big[1].width == 3413);
}
