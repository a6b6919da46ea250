// Orientation block: N-bit truncation of the moments and the fixed-point sin/cos.
#define BOOST_TEST_MODULE orientation
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>

#include "modules/orientation/orientation_kernel.hpp"

using namespace orbvp;

BOOST_AUTO_TEST_CASE(truncation_keeps_n_bits_of_the_larger_moment) {
    auto t = truncate_moments(1000, -3, 8);  // 1000 has 10 bits: both shifted right by 2
    BOOST_TEST(t.m10 == 250);
    BOOST_TEST(t.m01 == 0);
    t = truncate_moments(5, 3, 8);  // 3 bits: shifted left by 5
    BOOST_TEST(t.m10 == 160);
    BOOST_TEST(t.m01 == 96);
    t = truncate_moments(-44632, 20000, 8);  // 16 bits: >> 8
    BOOST_TEST(t.m10 == -174);
    BOOST_TEST(t.m01 == 78);
    t = truncate_moments(-44632, 20000, 20);  // fewer than 20 bits: nothing lost
    BOOST_TEST(t.m10 == -44632 * 16);
    BOOST_TEST(t.m01 == 20000 * 16);
    t = truncate_moments(0, 0, 8);
    BOOST_TEST(t.m10 == 0);
    BOOST_TEST(t.m01 == 0);
}

BOOST_AUTO_TEST_CASE(sin_cos_exact_values) {
    const OrientationConfig cfg;  // N = 8, Q1.14
    auto sc = orientation(1, 0, cfg);
    BOOST_TEST(sc.sin_q == 0);
    BOOST_TEST(sc.cos_q == 16384);
    sc = orientation(0, 7, cfg);
    BOOST_TEST(sc.sin_q == 16384);
    BOOST_TEST(sc.cos_q == 0);
    sc = orientation(-5, 0, cfg);
    BOOST_TEST(sc.sin_q == 0);
    BOOST_TEST(sc.cos_q == -16384);
    sc = orientation(3, 4, cfg);  // 0.8, 0.6 of 16384 = 13107.2, 9830.4
    BOOST_TEST(sc.sin_q == 13107);
    BOOST_TEST(sc.cos_q == 9830);
    sc = orientation(100, 100, cfg);  // 16384 / sqrt(2) = 11585.24
    BOOST_TEST(sc.sin_q == 11585);
    BOOST_TEST(sc.cos_q == 11585);
    sc = orientation(0, 0, cfg);  // no gradient: angle 0
    BOOST_TEST(sc.sin_q == 0);
    BOOST_TEST(sc.cos_q == 16384);
}

BOOST_AUTO_TEST_CASE(angles_in_range) {
    BOOST_TEST(angle_degrees({0, 16384}) == 0.0);
    BOOST_TEST(angle_degrees({16384, 0}) == 90.0);
    BOOST_TEST(angle_degrees({0, -16384}) == 180.0);
    BOOST_TEST(angle_degrees({-16384, 0}) == 270.0);
    const double a = angle_degrees({-1, 16384});
    BOOST_TEST(a > 359.99);
    BOOST_TEST(a < 360.0);
}

BOOST_AUTO_TEST_CASE(unit_norm_and_error_shrinks_with_word_length) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> d(-(1 << 20) + 1, (1 << 20) - 1);
    double worst[3] = {0, 0, 0};
    const int wls[3] = {6, 8, 20};
    for (int i = 0; i < 20000; ++i) {
        const int m10 = d(rng) >> (i % 12), m01 = d(rng) >> (i % 7);
        if (!m10 && !m01) continue;
        const double truth = std::atan2(double(m01), double(m10));
        for (int k = 0; k < 3; ++k) {
            OrientationConfig cfg;
            cfg.word_length = wls[k];
            const SinCos sc = orientation(m10, m01, cfg);
            const double norm = std::hypot(double(sc.sin_q), double(sc.cos_q)) / 16384.0;
            BOOST_TEST_REQUIRE(std::fabs(norm - 1.0) < 2e-4);
            double e = std::fabs(std::atan2(double(sc.sin_q), double(sc.cos_q)) - truth);
            e = std::min(e, 2 * M_PI - e);
            worst[k] = std::max(worst[k], e);
        }
    }
    BOOST_TEST_MESSAGE("worst angle error (rad): N=6 " << worst[0] << ", N=8 " << worst[1] << ", N=20 " << worst[2]);
    BOOST_TEST(worst[0] > worst[1]);
    BOOST_TEST(worst[1] > worst[2]);
    BOOST_TEST(worst[1] < 1.0 / 64);    // about one step of 7 magnitude bits
    BOOST_TEST(worst[2] < 1.0 / 8192);  // the Q1.14 output
}

BOOST_AUTO_TEST_CASE(frac_bits_scale_the_output) {
    OrientationConfig cfg;
    cfg.frac_bits = 20;
    const SinCos sc = orientation(3, 4, cfg);
    BOOST_TEST(sc.sin_q == 838861);  // 0.8 * 2^20 = 838860.8
    BOOST_TEST(sc.cos_q == 629146);  // 0.6 * 2^20 = 629145.6
}
