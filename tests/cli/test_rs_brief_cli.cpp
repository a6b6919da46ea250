// descriptor.rotation = rs_brief on real frames (`orbvp run --set ...`): the descriptor block
// gives the reference model's features bit for bit (`orbvp extract` with the same key), in LT
// and AT, synchronized and whole_image; its resources are its parts (no turned coordinates, no
// window multiplexers), far below steered BRIEF's engines; and the Verilog engine, which is
// steered BRIEF's, is refused with it before simulating.
#define BOOST_TEST_MODULE test_rs_brief_cli
#include "tlm/testing/sc_test_main.hpp"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

namespace fs = std::filesystem;
using orbvp::test::features;
using Run = orbvp::test::ReportRun;

namespace {

const orbvp::test::TwoFrameRuns& suite() {
    static const orbvp::test::TwoFrameRuns s("rs_brief_cli");
    return s;
}

const char* kRs = "--set descriptor.rotation=rs_brief";

double aluts(const Run& r, const char* block) { return r.report["resources"]["blocks"][block]["aluts"].get<double>(); }

}  // namespace

BOOST_AUTO_TEST_CASE(platform_describes_what_the_model_describes) {
    for (const std::string more : {"", " --set timing.style=at", " --set descriptor.buffering=whole_image",
                                   " --set descriptor.tests_per_cycle=8"})
        for (int f = 0; f < 2; ++f) {
            const std::string hw = features(suite().with(kRs + more), f);
            BOOST_TEST(hw.size() > 5000u);
            BOOST_TEST(hw == orbvp::test::extract_features(suite().scratch, f, kRs), more << " frame " << f);
        }
    BOOST_TEST(features(suite().with(kRs), 0) != features(suite().with(""), 0));  // other bits than steered BRIEF's
}

BOOST_AUTO_TEST_CASE(resources_from_its_parts) {
    const Run& steered = suite().with("");
    const Run& rs = suite().with(kRs);
    const auto& descriptor = rs.report["resources"]["blocks"]["descriptor"];
    for (const char* part : {"engines", "angle_bin", "bit_rotator", "descriptor_register"})
        BOOST_TEST(descriptor.at("parts").contains(part), part);
    // No pattern ROM: the block declares no memories at all, so the key may be absent.
    BOOST_TEST(!(descriptor.contains("memories") && descriptor["memories"].contains("pattern")));
    BOOST_TEST(aluts(rs, "descriptor") * 4 < aluts(steered, "descriptor"));
    // The same cycles per feature; its pattern stays within 15 pixels, so LB3 is the paper's 31
    // lines instead of the default pattern's 43 and the descriptor follows detection sooner.
    BOOST_TEST(rs.latency() <= steered.latency());
    BOOST_TEST(rs.report["resources"]["blocks"]["lb3"]["bram_bytes"].get<double>() <
               steered.report["resources"]["blocks"]["lb3"]["bram_bytes"].get<double>());
}

BOOST_AUTO_TEST_CASE(rtl_engine_refused) {
    const std::string out = suite().scratch / "out_rtl";
    const auto r = orbvp::test::run_program(
        ORBVP_BIN, "run " + suite().scenario + " -o " + out + " " + kRs + " --set descriptor.impl=rtl",
        suite().scratch);
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find("descriptor.impl") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("rs_brief") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(out));
}
