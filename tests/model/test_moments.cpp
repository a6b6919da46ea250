// Moments block: m10, m01 over the radius-15 disc (OpenCV's umax rows).
#define BOOST_TEST_MODULE moments
#include <boost/test/unit_test.hpp>
#include <random>

#include "modules/feature_detection/moments_kernel.hpp"

using namespace orbvp;

BOOST_AUTO_TEST_CASE(disc_table_and_area) {
    const std::array<int, 16> umax = {15, 15, 15, 15, 14, 14, 14, 13, 13, 12, 11, 10, 9, 8, 6, 3};
    BOOST_TEST(kDiscHalfWidth == umax);
    BOOST_TEST(disc_pixel_count() == 749);
}

BOOST_AUTO_TEST_CASE(constant_image_has_zero_moments) {
    const GrayImage img(64, 64, 200);
    const Moments m = disc_moments(img, 32, 32);
    BOOST_TEST(m.m10 == 0);
    BOOST_TEST(m.m01 == 0);
}

BOOST_AUTO_TEST_CASE(ramps) {
    // I = x: m10 = sum of u^2 over the disc = 44632, m01 = 0; I = y: the transpose.
    GrayImage rx(100, 100), ry(100, 100);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) rx.at(x, y) = std::uint8_t(x), ry.at(x, y) = std::uint8_t(y);
    for (auto [x, y] : {std::pair{15, 15}, std::pair{50, 40}, std::pair{84, 84}}) {
        const Moments a = disc_moments(rx, x, y), b = disc_moments(ry, x, y);
        BOOST_TEST(a.m10 == 44632);
        BOOST_TEST(a.m01 == 0);
        BOOST_TEST(b.m10 == 0);
        BOOST_TEST(b.m01 == 44632);
    }
}

BOOST_AUTO_TEST_CASE(equals_brute_force_over_the_disc) {
    std::mt19937 rng(7);
    GrayImage img(80, 70);
    for (auto& p : img.pixels) p = std::uint8_t(rng());
    for (int y = 15; y < 70 - 15; y += 3)
        for (int x = 15; x < 80 - 15; x += 4) {
            long m10 = 0, m01 = 0;
            for (int v = -15; v <= 15; ++v)
                for (int u = -kDiscHalfWidth[std::abs(v)]; u <= kDiscHalfWidth[std::abs(v)]; ++u) {
                    m10 += u * img.at(x + u, y + v);
                    m01 += v * img.at(x + u, y + v);
                }
            const Moments m = disc_moments(img, x, y);
            BOOST_TEST_REQUIRE(m.m10 == m10);
            BOOST_TEST_REQUIRE(m.m01 == m01);
        }
}

BOOST_AUTO_TEST_CASE(extreme_values_fit_21_bits) {
    // Right half white: the largest |m10| an 8-bit patch can give.
    GrayImage img(31, 31, 0);
    for (int y = 0; y < 31; ++y)
        for (int x = 16; x < 31; ++x) img.at(x, y) = 255;
    const Moments m = disc_moments(img, 15, 15);
    long expect = 0;
    for (int v = -15; v <= 15; ++v)
        for (int u = 1; u <= kDiscHalfWidth[std::abs(v)]; ++u) expect += 255L * u;
    BOOST_TEST(m.m10 == expect);
    BOOST_TEST(m.m01 == 0);
    BOOST_TEST(m.m10 < (1 << 20));  // sign + 20 magnitude bits: orientation.word_length=20 is lossless
}
