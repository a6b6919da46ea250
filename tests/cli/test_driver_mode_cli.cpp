// driver.mode = per_level on real frames: the driver programs, starts and waits for each level.
// The features are the command list's, bit for bit (LT and AT); a frame is never faster than
// with the command list; the Control Unit's waits for the software are DRIVER commands, bound
// by software, which `orbvp explain` lists with their share of the frame.
#define BOOST_TEST_MODULE test_driver_mode_cli
#include "tlm/testing/sc_test_main.hpp"

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

#include <fstream>
#include <regex>

using orbvp::test::features;
using Run = orbvp::test::ReportRun;

namespace {

const orbvp::test::TwoFrameRuns& suite() {
    static const orbvp::test::TwoFrameRuns s("driver_mode_cli");
    return s;
}

double frame_ms(const Run& r, int f) { return r.report.at("frames").at(f).at("latency_ms").get<double>(); }

}  // namespace

BOOST_AUTO_TEST_CASE(per_level_same_features_never_faster) {
    for (const std::string style : {"", " --set timing.style=at"}) {
        const Run& list = suite().with(style);
        const Run& per_level = suite().with("--set driver.mode=per_level" + style);
        for (int f = 0; f < 2; ++f) {
            BOOST_TEST(features(per_level, f) == features(list, f), style << " frame " << f);
            BOOST_TEST(frame_ms(per_level, f) > frame_ms(list, f), style << " frame " << f);
            // Level 1 waits for the driver: a DRIVER command between level 0's SIGNAL and RESIZE 1.
            const nlohmann::json& cmds = per_level.report.at("frames").at(f).at("commands");
            int drivers = 0;
            for (const auto& c : cmds)
                if (c.at("command") == "DRIVER") {
                    ++drivers;
                    BOOST_TEST(c.at("level") == 1);
                    BOOST_TEST(c.at("bound_by") == "software");
                    BOOST_TEST(c.at("end_cycle").get<double>() > c.at("start_cycle").get<double>());
                }
            BOOST_TEST(drivers == 1, style << " frame " << f);
        }
    }
}

BOOST_AUTO_TEST_CASE(explain_shows_the_software_share) {
    const Run& per_level = suite().with("--set driver.mode=per_level");
    BOOST_TEST(per_level.report.at("parameters").at("driver.mode") == "per_level");
    const auto r = orbvp::test::run_program(ORBVP_BIN, "explain " + per_level.dir, suite().scratch);
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(r.out.find("| DRIVER 1 |") != std::string::npos, r.out);
    BOOST_TEST(r.out.find("| software |") != std::string::npos, r.out);
}

// scenarios/minimal.yaml: every parameter argued in a comment (a source or an assumption); it
// runs like the other bundled scenarios (the reference model's features, bit for bit, none
// dropped), with one level and the per-level driver, and is smaller than the paper's design.
BOOST_AUTO_TEST_CASE(minimal_scenario_is_argued_and_runs) {
    static const std::regex source("paper|Vitis Vision|Stratix V|Table I|Yosys|TUM|assumption");
    BOOST_TEST(orbvp::test::argued_parameters("scenarios/minimal.yaml", source) >= 15);

    const Run& minimal = orbvp::test::run_once(suite().scratch, "scenarios/minimal.yaml", "--set frames.count=1");
    const Run& paper = orbvp::test::run_once(suite().scratch, "scenarios/fang2017.yaml", "--set frames.count=1");
    const nlohmann::json& frame = minimal.report.at("frames").at(0);
    BOOST_TEST(frame.at("status") == "ok");
    BOOST_TEST(frame.at("features_per_level").size() == 1u);
    BOOST_TEST(frame.at("dropped_per_level").at(0) == 0);
    BOOST_TEST(minimal.report.at("parameters").at("driver.mode") == "per_level");
    std::string sets;
    for (const char* k : {"pyramid.levels", "fast.threshold", "orientation.word_length", "descriptor.pattern_region",
                          "features.max_per_level"}) {
        const nlohmann::json& v = minimal.report.at("parameters").at(k);
        sets += std::string(" --set ") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
    }
    const std::string model = orbvp::test::extract_features(suite().scratch, 0, sets);
    BOOST_TEST(features(minimal, 0) == model);
    for (const char* r : {"aluts", "registers", "bram_bytes"})
        BOOST_TEST(minimal.report.at("resources").at("total").at(r).get<double>() <
                       paper.report.at("resources").at("total").at(r).get<double>(),
                   r);
}
