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

// The square root's argument, (m10^2 + m01^2) << 2F, reaches 2^83 at N = 21, F = 20: the
// kernel's two-word arithmetic (32-bit ARM has no 128-bit integer) against 128-bit integers.
BOOST_AUTO_TEST_CASE(square_root_past_64_bits_is_exact) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::int32_t> moment(-(1 << 21), 1 << 21);
    int mismatches = 0, checked = 0;
    for (const int f : {12, 14, 20})
        for (int i = 0; i < 20000; ++i) {
            const OrientationConfig cfg(21, f);
            const std::int32_t m10 = i < 8 ? 3 << i : moment(rng), m01 = i < 8 ? 4 << i : moment(rng);
            const TruncatedMoments t = truncate_moments(m10, m01, cfg.word_length);
            if (t.m10 == 0 && t.m01 == 0) continue;
            const unsigned __int128 v = (unsigned __int128)(std::int64_t(t.m10) * t.m10 + std::int64_t(t.m01) * t.m01)
                                        << (2 * f);
            auto r = std::uint64_t(std::sqrt(static_cast<long double>(v)));
            while ((unsigned __int128)r * r > v) --r;
            while ((unsigned __int128)(r + 1) * (r + 1) <= v) ++r;
            const std::int64_t one = std::int64_t(1) << f, root = std::int64_t(r);
            auto divide = [&](std::int64_t num) {
                const std::int64_t q = std::min<std::int64_t>(one, ((std::llabs(num) << (2 * f)) + root / 2) / root);
                return std::int32_t(num < 0 ? -q : q);
            };
            const SinCos sc = orientation(m10, m01, cfg);
            mismatches += sc.sin_q != divide(t.m01) || sc.cos_q != divide(t.m10);
            ++checked;
        }
    BOOST_TEST(checked > 59000);
    BOOST_TEST(mismatches == 0);
}
