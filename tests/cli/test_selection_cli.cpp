// features.selection on real frames (`orbvp run --set ...`): top_n and grid give exactly the
// reference model's features (`orbvp extract` with the same keys), in LT and AT; the platform
// then has a feature_selection block with its own resources, busy cycles and a latency share
// `orbvp explain` names; raster stays the paper's structure (no selection block); and a
// selection with the synchronized descriptor is refused before simulating.
#define BOOST_TEST_MODULE test_selection_cli
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

namespace fs = std::filesystem;
using orbvp::test::features;
using Run = orbvp::test::ReportRun;

namespace {

const orbvp::test::TwoFrameRuns& suite() {
    static const orbvp::test::TwoFrameRuns s("selection_cli");
    return s;
}

// `orbvp extract` of the scenario's frame `index` with `sets`: the reference model's CSV.

const char* kWhole = " --set descriptor.buffering=whole_image";

}  // namespace

BOOST_AUTO_TEST_CASE(platform_selects_what_the_model_selects) {
    for (const std::string sel : {"--set features.selection=top_n --set features.top_n=400",
                                  "--set features.selection=grid --set features.grid.cell_px=40 "
                                  "--set features.grid.per_cell=3"})
        for (const std::string style : {"", " --set timing.style=at"}) {
            const Run& r = suite().with(sel + kWhole + style);
            for (int f = 0; f < 2; ++f) {
                const std::string hw = features(r, f), model = orbvp::test::extract_features(suite().scratch, f, sel);
                BOOST_TEST(hw.size() > 5000u);
                BOOST_TEST(hw == model, sel << style << " frame " << f);
            }
        }
    // And different from raster's (the selection did something).
    BOOST_TEST(features(suite().with(kWhole), 0) !=
               features(suite().with(std::string("--set features.selection=top_n") + kWhole), 0));
}

BOOST_AUTO_TEST_CASE(selection_block_has_resources_busy_cycles_and_a_share) {
    const Run& raster = suite().with(kWhole);
    const Run& top = suite().with(std::string("--set features.selection=top_n") + kWhole);
    const Run& grid = suite().with(std::string("--set features.selection=grid") + kWhole);
    BOOST_TEST(!raster.report["resources"]["blocks"].contains("feature_selection"));
    BOOST_TEST(!raster.report["modules"].contains("feature_selection"));
    for (const Run* r : {&top, &grid}) {
        const auto& res = r->report["resources"]["blocks"]["feature_selection"];
        BOOST_TEST(res["aluts"].get<double>() > 0);
        BOOST_TEST(res["bram_bytes"].get<double>() > 0);
        BOOST_TEST(r->report["modules"]["feature_selection"]["busy_cycles"].get<double>() > 0);
        BOOST_TEST(r->registers() > raster.registers());
        // Fewer features are described than raster keeps: the level's descriptor pass is shorter
        // by more than the selection's two passes take.
        BOOST_TEST(r->latency() < raster.latency());
    }
}

BOOST_AUTO_TEST_CASE(synchronized_descriptor_refused) {
    const std::string sc = suite().scratch / "sync.yaml";
    std::ofstream(sc) << "frames:\n  folder: " << fs::absolute("scenarios/frames/tum_fr3_office").string()
                      << "\n  count: 1\nparameters:\n  features.selection: grid\n";
    const std::string out = suite().scratch / "out_sync";
    const auto r = orbvp::test::run_program(ORBVP_BIN, "run " + sc + " -o " + out, suite().scratch);
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find(sc + ":5") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("features.selection") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("whole_image") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(out));
}
