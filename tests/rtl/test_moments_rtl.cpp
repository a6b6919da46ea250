// The Verilated moments unit against the golden kernel (disc_moments() of
// modules/feature_detection/moments_kernel.cpp): m10 and m01 bit for bit on the window of every
// keypoint of real frames and on corner-case windows, at the folding factors the command line
// names (checked_points()); and the unit's measured latency and initiation interval against the TLM's.
#define BOOST_TEST_MODULE moments_rtl
#include <boost/test/unit_test.hpp>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "modules/accelerator/accel_config.hpp"
#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/feature_detection/rtl/moments_rtl.hpp"
#include "tests/rtl/rtl_support.hpp"
#include "tlm/config/param_set.hpp"

using namespace orbvp;

namespace {

constexpr int kSide = 2 * kPatchRadius + 1;
using Window = std::array<std::uint8_t, kSide * kSide>;  // RB1, row-major

const std::uint8_t* centre_of(const Window& w) { return w.data() + kPatchRadius * kSide + kPatchRadius; }

// The RB1 window of every keypoint the reference model keeps on both levels of real frames.
const std::vector<Window>& keypoint_windows() {
    static const std::vector<Window> all = [] {
        std::vector<Window> w;
        test::for_each_keypoint([&](const GrayImage& img, const Feature& f) {
            Window win;
            for (int v = 0; v < kSide; ++v)
                for (int u = 0; u < kSide; ++u)
                    win[std::size_t(v * kSide + u)] = img.row(f.y + v - kPatchRadius)[f.x + u - kPatchRadius];
            // The extractor's moments are the kernel's on this window: the test of the test.
            const Moments m = disc_moments(centre_of(win), kSide);
            BOOST_TEST_REQUIRE((m.m10 == f.m10 && m.m01 == f.m01));
            w.push_back(win);
        });
        return w;
    }();
    return all;
}

// Windows at the extremes: all 0, all 255, each half and each quadrant at 255 (the paper's
// +-624750 on either moment), a single 255 at every one of the 961 positions (each pixel's
// weight, and zero outside the disc), a checkerboard, ramps, and random windows.
std::vector<Window> corner_cases() {
    std::vector<Window> out;
    auto make = [&](auto pixel) {
        Window w;
        for (int v = -kPatchRadius; v <= kPatchRadius; ++v)
            for (int u = -kPatchRadius; u <= kPatchRadius; ++u)
                w[std::size_t((v + kPatchRadius) * kSide + u + kPatchRadius)] = std::uint8_t(pixel(u, v));
        out.push_back(w);
    };
    make([](int, int) { return 0; });
    make([](int, int) { return 255; });
    make([](int u, int) { return u > 0 ? 255 : 0; });
    make([](int u, int) { return u < 0 ? 255 : 0; });
    make([](int, int v) { return v > 0 ? 255 : 0; });
    make([](int, int v) { return v < 0 ? 255 : 0; });
    make([](int u, int v) { return u >= 0 && v >= 0 ? 255 : 0; });
    make([](int u, int v) { return u <= 0 && v <= 0 ? 255 : 0; });
    make([](int u, int v) { return (u + v) & 1 ? 255 : 0; });
    make([](int u, int v) { return 8 * (u + kPatchRadius) + v + kPatchRadius; });
    make([](int u, int v) { return 255 - 8 * (v + kPatchRadius) - u - kPatchRadius; });
    for (int i = 0; i < kSide * kSide; ++i) {
        Window w{};
        w[std::size_t(i)] = 255;
        out.push_back(w);
    }
    std::mt19937 rng(21);
    std::uniform_int_distribution<int> d(0, 255);
    for (int i = 0; i < 2000; ++i) {
        Window w;
        for (auto& p : w) p = std::uint8_t(d(rng));
        out.push_back(w);
    }
    return out;
}

std::vector<const std::uint8_t*> centres(const std::vector<Window>& w) {
    std::vector<const std::uint8_t*> c;
    for (const Window& x : w) c.push_back(centre_of(x));
    return c;
}

// The folding factors this run checks: those after `--` on its command line (CTest gives the
// default tests the unfolded unit and the most folded one, the slow test the points between),
// else every one this build Verilated.
std::vector<int> checked_points() {
    const auto& suite = boost::unit_test::framework::master_test_suite();
    std::vector<int> c;
    for (int i = 1; i < suite.argc; ++i) c.push_back(std::stoi(suite.argv[i]));
    if (c.empty()) c.assign(moments_rtl_points().begin(), moments_rtl_points().end());
    return c;
}

int mismatches(int cycles_per_feature, const std::vector<Window>& in) {
    MomentsRtl rtl(cycles_per_feature);
    RtlStreamTiming timing;
    const std::vector<Moments> out = rtl.stream(centres(in), kSide, timing);
    BOOST_TEST_REQUIRE(out.size() == in.size());
    int bad = 0;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Moments want = disc_moments(centre_of(in[i]), kSide);
        if (out[i].m10 != want.m10 || out[i].m01 != want.m01) {
            if (++bad <= 5)
                BOOST_TEST_MESSAGE("C=" << cycles_per_feature << " window " << i << ": rtl " << out[i].m10 << "/"
                                        << out[i].m01 << ", kernel " << want.m10 << "/" << want.m01);
        }
    }
    return bad;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_build_verilated_the_unfolded_unit_and_a_folded_one) {
    const auto& p = moments_rtl_points();
    BOOST_TEST(std::count(p.begin(), p.end(), 1) == 1);
    BOOST_TEST(std::count_if(p.begin(), p.end(), [](int c) { return c > 1; }) >= 1);
}

BOOST_AUTO_TEST_CASE(every_bit_equals_the_kernel_on_real_keypoints) {
    const auto& w = keypoint_windows();
    BOOST_TEST_REQUIRE(w.size() > 10000u);
    BOOST_TEST_MESSAGE(w.size() << " keypoints");
    for (int c : checked_points()) BOOST_TEST(mismatches(c, w) == 0, "moments.cycles_per_feature " << c);
}

BOOST_AUTO_TEST_CASE(every_bit_equals_the_kernel_on_corner_cases) {
    const auto w = corner_cases();
    // The extremes: m10 of the right half at 255 is the largest any window gives (the paper's
    // range, +-624750, is 510 wider than this disc reaches).
    BOOST_TEST(disc_moments(centre_of(w[2]), kSide).m10 == 624240);
    BOOST_TEST(disc_moments(centre_of(w[5]), kSide).m01 == -624240);
    for (int c : checked_points()) BOOST_TEST(mismatches(c, w) == 0, "moments.cycles_per_feature " << c);
}

// The TLM's moments timing (AccelConfig: moments.latency_cycles in force, moments.cycles_per_feature
// the interval at which the FeatureDetectionModule hands corners on) against what the RTL takes at
// each folding factor. Tolerance: 0 cycles.
BOOST_AUTO_TEST_CASE(tlm_timing_equals_the_measured_rtl_latency_and_initiation_interval) {
    const auto& w = keypoint_windows();
    const std::vector<Window> burst(w.begin(), w.begin() + 300);
    for (int c : checked_points()) {
        BOOST_TEST_CONTEXT("moments.cycles_per_feature " << c) {
            ParamSet params;
            AccelConfig::declare(params);
            params.set("moments.cycles_per_feature", std::to_string(c), "test");
            const AccelConfig cfg = AccelConfig::from(params);
            const auto tlm_latency = std::uint64_t(cfg.feature_detection.moments_latency_cycles);
            const auto tlm_interval = std::uint64_t(cfg.feature_detection.moments_cycles_per_feature);

            MomentsRtl rtl(c);
            RtlStreamTiming t;
            rtl.stream(centres(burst), kSide, t);
            BOOST_TEST(t.latency_cycles == tlm_latency);
            BOOST_TEST(t.initiation_interval == tlm_interval);
            BOOST_TEST(t.total_cycles == tlm_latency + (burst.size() - 1) * tlm_interval);
            std::uint64_t alone = 0;
            rtl.compute(centre_of(w[0]), kSide, alone);  // what the platform's adapter measures per corner
            BOOST_TEST(alone == tlm_latency);
        }
    }
}

BOOST_AUTO_TEST_CASE(a_factor_not_verilated_is_a_configuration_error) {
    try {
        MomentsRtl rtl(3);
        BOOST_FAIL("expected a configuration error");
    } catch (const ParamError& e) {
        const std::string what = e.what();
        BOOST_TEST(what.find("moments.impl") != std::string::npos);
        BOOST_TEST(what.find("moments.cycles_per_feature = 3") != std::string::npos);
    }
}
