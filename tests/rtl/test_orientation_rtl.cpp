// The Verilated orientation unit against the golden kernel (orientation() of
// modules/orientation/orientation_kernel.cpp): every bit of sin/cos on the moments of every
// keypoint of real frames and on the corner cases of the 21-bit range, at every parameter point
// this build Verilated; and the pipeline's measured latency and initiation interval.
#define BOOST_TEST_MODULE orientation_rtl
#include <boost/test/unit_test.hpp>
#include <random>
#include <string>
#include <vector>

#include "modules/accelerator/accel_config.hpp"
#include "modules/orientation/orientation_kernel.hpp"
#include "modules/orientation/rtl/orientation_rtl.hpp"
#include "tests/rtl/rtl_support.hpp"
#include "tlm/config/param_set.hpp"

using namespace orbvp;

namespace {

// Moments of every keypoint the reference model keeps on both levels of real frames (the moments
// do not depend on the word length).
const std::vector<Moments>& keypoint_moments() {
    static const std::vector<Moments> all = [] {
        std::vector<Moments> m;
        test::for_each_keypoint([&](const GrayImage&, const Feature& f) { m.push_back({f.m10, f.m01}); });
        return m;
    }();
    return all;
}

// The edges of the paper's range (+-624750), of the 21-bit ports, zero and tiny moments, ties,
// and a uniform sweep over the ports' whole range.
std::vector<Moments> corner_cases() {
    std::vector<Moments> m;
    const std::int32_t edges[] = {
        0,          1,     -1,    2, 3, -3, 127, 128, 255, -256, 624750, -624750, (1 << 20) - 1, -(1 << 20) + 1,
        -(1 << 20), 44632, -20000};
    for (auto a : edges)
        for (auto b : edges) m.push_back({a, b});
    std::mt19937 rng(9);
    std::uniform_int_distribution<std::int32_t> d(-(1 << 20), (1 << 20) - 1);
    for (int i = 0; i < 20000; ++i) m.push_back({d(rng) >> (i % 21), d(rng) >> (i % 13)});
    return m;
}

int mismatches(const OrientationRtlPoint& p, const std::vector<Moments>& in) {
    OrientationRtl rtl(p);
    RtlStreamTiming timing;
    const std::vector<SinCos> out = rtl.stream(in, timing);
    BOOST_TEST_REQUIRE(out.size() == in.size());
    const OrientationConfig cfg{p.word_length, p.frac_bits};
    int bad = 0;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const SinCos want = orientation(in[i].m10, in[i].m01, cfg);
        if (out[i].sin_q != want.sin_q || out[i].cos_q != want.cos_q) {
            if (++bad <= 5)
                BOOST_TEST_MESSAGE(orientation_style_name(p.style)
                                   << " N=" << p.word_length << " (" << in[i].m10 << ", " << in[i].m01 << "): rtl "
                                   << out[i].sin_q << "/" << out[i].cos_q << ", kernel " << want.sin_q << "/"
                                   << want.cos_q);
        }
    }
    return bad;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_build_verilated_the_papers_word_length_in_every_style) {
    for (OrientationStyle style :
         {OrientationStyle::Pipelined, OrientationStyle::Iterative, OrientationStyle::Folded}) {
        bool paper = false;
        for (const auto& p : orientation_rtl_points())
            paper |= p.style == style && p.word_length == 8 && p.frac_bits == 14;
        BOOST_TEST(paper, orientation_style_name(style));
    }
}

BOOST_AUTO_TEST_CASE(every_bit_equals_the_kernel_on_real_keypoints) {
    const auto& m = keypoint_moments();
    BOOST_TEST_REQUIRE(m.size() > 10000u);
    BOOST_TEST_MESSAGE(m.size() << " keypoints");
    for (const auto& p : orientation_rtl_points()) {
        BOOST_TEST_CONTEXT(orientation_style_name(p.style)
                           << ", word_length " << p.word_length << ", frac_bits " << p.frac_bits) {
            BOOST_TEST(mismatches(p, m) == 0);
        }
    }
}

BOOST_AUTO_TEST_CASE(every_bit_equals_the_kernel_on_corner_cases) {
    const auto m = corner_cases();
    for (const auto& p : orientation_rtl_points()) {
        BOOST_TEST_CONTEXT(orientation_style_name(p.style)
                           << ", word_length " << p.word_length << ", frac_bits " << p.frac_bits) {
            BOOST_TEST(mismatches(p, m) == 0);
        }
    }
}

// The TLM model's orientation timing (AccelConfig: orientation.latency_cycles in force and the
// style's initiation interval) against what each style's RTL takes. Tolerance: 0 cycles, since
// the TLM's figures are the RTL's clock counts (orientation_rtl_latency, _interval); a
// difference is a bug in one of them.
BOOST_AUTO_TEST_CASE(tlm_timing_equals_the_measured_rtl_latency_and_initiation_interval) {
    const auto& m = keypoint_moments();
    const std::vector<Moments> burst(m.begin(), m.begin() + 500);
    for (const auto& p : orientation_rtl_points()) {
        BOOST_TEST_CONTEXT(orientation_style_name(p.style) << ", word_length " << p.word_length) {
            ParamSet params;
            AccelConfig::declare(params);
            params.set("orientation.rtl_style", orientation_style_name(p.style), "test");
            params.set("orientation.word_length", std::to_string(p.word_length), "test");
            params.set("orientation.frac_bits", std::to_string(p.frac_bits), "test");
            const AccelConfig cfg = AccelConfig::from(params);
            const auto tlm_latency = std::uint64_t(cfg.orientation.latency_cycles);
            // OrientationModule: busy this long a feature, the next one waiting
            const auto tlm_interval = std::uint64_t(cfg.orientation.initiation_interval);

            OrientationRtl rtl(p);
            RtlStreamTiming t;
            rtl.stream(burst, t);
            BOOST_TEST(t.latency_cycles == tlm_latency);
            BOOST_TEST(t.initiation_interval == tlm_interval);
            BOOST_TEST(t.total_cycles == tlm_latency + (burst.size() - 1) * tlm_interval);
            std::uint64_t alone = 0;
            rtl.compute(m[0].m10, m[0].m01, alone);  // what the platform's adapter measures per feature
            BOOST_TEST(alone == tlm_latency);
        }
    }
}

BOOST_AUTO_TEST_CASE(moments_beyond_the_ports_are_refused) {
    const auto& p = orientation_rtl_points().front();
    OrientationRtl rtl(p);
    std::uint64_t latency = 0;
    BOOST_CHECK_THROW(rtl.compute(1 << 20, 0, latency), std::out_of_range);
    BOOST_CHECK_THROW(rtl.compute(0, -(1 << 20) - 1, latency), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(a_point_not_verilated_is_a_configuration_error) {
    try {
        OrientationRtl rtl({OrientationStyle::Folded, 13, 9});
        BOOST_FAIL("expected a configuration error");
    } catch (const ParamError& e) {
        const std::string what = e.what();
        BOOST_TEST(what.find("orientation.impl") != std::string::npos);
        BOOST_TEST(what.find("orientation.rtl_style = folded") != std::string::npos);
        BOOST_TEST(what.find("orientation.word_length = 13") != std::string::npos);
    }
}
