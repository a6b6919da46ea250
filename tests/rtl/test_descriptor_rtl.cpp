// The Verilated descriptor engine (modules/descriptor/rtl/descriptor_engine.v) against the golden
// kernel (rotate_pattern + describe of modules/descriptor/descriptor_kernel.cpp): every bit of
// the descriptor of every feature of real frames, at every tests-per-cycle point this build
// Verilated and with both rotation senses and polarities; and the engine's measured timing
// against the TLM's descriptor parameters.
#define BOOST_TEST_MODULE descriptor_rtl
#include <boost/test/unit_test.hpp>
#include <string>
#include <vector>

#include "modules/accelerator/accel_config.hpp"
#include "modules/descriptor/rtl/descriptor_rtl.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "modules/common/image_io.hpp"
#include "tlm/config/param_set.hpp"

using namespace orbvp;

namespace {

AccelConfig config(const std::vector<std::pair<std::string, std::string>>& set) {
    ParamSet params;
    AccelConfig::declare(params);
    for (const auto& [k, v] : set) params.set(k, v, "test");
    return AccelConfig::from(params);
}

// Descriptors of every feature of `frames` that differ between the RTL at `tests_per_cycle`
// and the kernel (the extractor's), with the configuration `set`.
int mismatches(int tests_per_cycle, const std::vector<std::string>& frames,
               const std::vector<std::pair<std::string, std::string>>& set, std::size_t& described) {
    const AccelConfig cfg = config(set);
    const OrbExtractor ex{cfg.orb};
    DescriptorRtl rtl(tests_per_cycle, cfg.orb.orientation.frac_bits, cfg.lb3_half, cfg.orb.descriptor_rotation,
                      cfg.orb.descriptor_polarity);
    int bad = 0;
    for (const auto& path : frames) {
        const ExtractResult r = ex.extract(load_gray_image(path));
        for (const LevelResult& level : r.levels)
            for (const Feature& f : level.features) {
                DescriptorRtlTiming timing;
                const Descriptor d = rtl.describe(level.smoothed.row(f.y) + f.x, level.smoothed.width, cfg.orb.pattern,
                                                  {f.sin_q, f.cos_q}, timing);
                ++described;
                if (d != f.descriptor && ++bad <= 3)
                    BOOST_TEST_MESSAGE(path << " T=" << tests_per_cycle << " feature (" << f.x << ", " << f.y
                                            << ") differs");
            }
    }
    return bad;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_build_verilated_the_papers_points) {
    std::vector<int> t;
    for (const auto& p : descriptor_rtl_points()) t.push_back(p.tests_per_cycle);
    BOOST_TEST(t == (std::vector<int>{1, 8, 32}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(every_bit_equals_the_kernel_on_real_frames) {
    const std::vector<std::string> frames = {"scenarios/frames/tum_fr3_office/1341847980.722988.png",
                                             "tests/data/tum_fr1_desk/01.png", "tests/data/oxford/graf/img1.png"};
    for (const auto& p : descriptor_rtl_points()) {
        BOOST_TEST_CONTEXT("tests_per_cycle " << p.tests_per_cycle) {
            std::size_t described = 0;
            BOOST_TEST(mismatches(p.tests_per_cycle, frames, {}, described) == 0);
            BOOST_TEST(described > 1500u);
        }
    }
}

// The other rotation sense and polarity, and the disc pattern (the paper's 31-line RB3, inside
// the engine's larger window).
BOOST_AUTO_TEST_CASE(every_bit_equals_the_kernel_with_the_other_options) {
    const std::vector<std::string> frames = {"tests/data/oxford/graf/img1.png"};
    const std::vector<std::pair<std::string, std::string>> options = {
        {"descriptor.rotation", "paper"}, {"descriptor.polarity", "opencv"}, {"descriptor.pattern_region", "disc"}};
    for (const auto& option : options) {
        BOOST_TEST_CONTEXT(option.first << " = " << option.second) {
            std::size_t described = 0;
            BOOST_TEST(mismatches(8, frames, {option}, described) == 0);
            BOOST_TEST(described > 500u);
        }
    }
}

// The TLM's descriptor timing (DescriptorParams: a feature holds the buffers
// ceil(256 / tests_per_cycle) + descriptor.latency_cycles clocks) against what the RTL takes.
// Tolerance: 0 cycles, since the parameter is the engine's depth and the rate a group a clock.
BOOST_AUTO_TEST_CASE(tlm_timing_equals_the_measured_rtl_cycles) {
    const OrbExtractor ex{OrbConfig{}};
    const ExtractResult r = ex.extract(load_gray_image("tests/data/tum_fr1_desk/01.png"));
    const LevelResult& level = r.levels[0];
    BOOST_TEST_REQUIRE(!level.features.empty());
    const Feature& f = level.features.front();
    for (const auto& p : descriptor_rtl_points()) {
        BOOST_TEST_CONTEXT("tests_per_cycle " << p.tests_per_cycle) {
            const AccelConfig cfg = config({{"descriptor.tests_per_cycle", std::to_string(p.tests_per_cycle)}});
            DescriptorRtl rtl(p.tests_per_cycle, p.frac_bits, cfg.lb3_half, cfg.orb.descriptor_rotation,
                              cfg.orb.descriptor_polarity);
            DescriptorRtlTiming t;
            rtl.describe(level.smoothed.row(f.y) + f.x, level.smoothed.width, cfg.orb.pattern, {f.sin_q, f.cos_q}, t);
            BOOST_TEST(t.stream.total_cycles == std::uint64_t(cfg.descriptor.cycles_per_feature()));
            BOOST_TEST(t.groups == (256 + p.tests_per_cycle - 1) / p.tests_per_cycle);
            BOOST_TEST(t.stream.initiation_interval == (t.groups > 1 ? 1u : 0u));  // a group a clock
            BOOST_TEST(t.stream.latency_cycles == std::uint64_t(cfg.descriptor.latency_cycles) + 1);
        }
    }
}

// The comparison can fail: the engine with the other polarity gives the complement.
BOOST_AUTO_TEST_CASE(the_other_polarity_gives_the_complement) {
    const AccelConfig cfg = config({});
    const OrbConfig& orb = cfg.orb;
    const OrbExtractor ex{orb};
    const ExtractResult r = ex.extract(load_gray_image("tests/data/tum_fr1_desk/01.png"));
    const LevelResult& level = r.levels[0];
    BOOST_TEST_REQUIRE(level.features.size() > 100u);
    DescriptorRtl rtl(8, orb.orientation.frac_bits, cfg.lb3_half, orb.descriptor_rotation, BitPolarity::OpenCv);
    for (const Feature& f : level.features) {
        DescriptorRtlTiming t;
        Descriptor d =
            rtl.describe(level.smoothed.row(f.y) + f.x, level.smoothed.width, orb.pattern, {f.sin_q, f.cos_q}, t);
        for (auto& b : d) b = std::uint8_t(~b);
        BOOST_TEST((d == f.descriptor));
    }
}

BOOST_AUTO_TEST_CASE(a_point_not_verilated_is_a_configuration_error) {
    try {
        DescriptorRtl rtl(3, 14, 15, RotationSense::Steer, BitPolarity::Paper);
        BOOST_FAIL("expected a configuration error");
    } catch (const ParamError& e) {
        const std::string what = e.what();
        BOOST_TEST(what.find("descriptor.impl") != std::string::npos);
        BOOST_TEST(what.find("descriptor.tests_per_cycle = 3") != std::string::npos);
    }
}
