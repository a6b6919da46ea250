// The whole SoC (ARM task + driver, camera, DDR, AXI, accelerator) on 3 real TUM frames: every
// frame's records, read back from DDR by the driver, are bit-identical to the reference model;
// the per-level counters agree; the latency covers the accelerator's cycles; and two runs of the
// `orbvp` binary on the same scenario give identical reports.
#define BOOST_TEST_MODULE test_end_to_end
#include "tlm/testing/sc_test_main.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "modules/common/image_io.hpp"
#include "platform/run/scenario_run.hpp"
#include "platform/soc/soc.hpp"
#include "tests/cli/cli_support.hpp"

using namespace orbvp;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kFrames = {"scenarios/frames/tum_fr3_office/1341847980.722988.png",
                                          "scenarios/frames/tum_fr3_office/1341847981.726650.png",
                                          "scenarios/frames/tum_fr3_office/1341847982.730674.png"};

ParamSet soc_params() {
    ParamSet p;
    SocConfig::declare(p);
    return p;
}
std::vector<GrayImage> load_frames() {
    std::vector<GrayImage> v;
    for (const auto& f : kFrames) v.push_back(load_gray_image(f));
    return v;
}

struct SocBench {
    ParamSet params = soc_params();
    SocConfig cfg = SocConfig::from(params);
    std::vector<GrayImage> frames = load_frames();
    Soc soc{"soc", cfg, frames};
    std::vector<sw::FrameReport> reports;
    int skipped = -1;
    SocBench() {
        const sw::FrameTaskConfig task =
            standard_task_config(cfg, int(frames.size()), frames[0].width, frames[0].height);
        soc.cpu0.set_task([this, task](sw::BusIo& io) {
            sw::OrbDriver driver(io, SocConfig::kOrbRegsBase, SocConfig::kOrbImemBase);
            sw::SlamFrontend frontend(level_scales(cfg));
            skipped = sw::run_frame_task(io, driver, frontend, task,
                                         [this](const sw::FrameReport& r) { reports.push_back(r); });
        });
    }
};
ORBVP_TEST_BENCH(SocBench, bench)

bool ran = false;
void run_once() {
    if (ran) return;
    ran = true;
    testing::run(sc_core::sc_time(2, sc_core::SC_SEC));
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

BOOST_AUTO_TEST_CASE(task_finishes_every_frame) {
    run_once();
    SocBench& b = bench();
    BOOST_REQUIRE(b.soc.cpu0.finished());
    BOOST_TEST(b.soc.cpu0.bus_errors() == 0u);
    BOOST_TEST(b.skipped == 0);
    BOOST_REQUIRE(b.reports.size() == 3u);
    for (std::size_t i = 0; i < b.reports.size(); ++i) {
        BOOST_TEST(b.reports[i].index == int(i));
        BOOST_TEST(b.reports[i].result.ok());
        BOOST_TEST(b.reports[i].result.error_code == 0u);
    }
}

BOOST_AUTO_TEST_CASE(features_equal_the_reference_model) {
    run_once();
    SocBench& b = bench();
    const OrbExtractor model(b.cfg.accel.orb);
    for (const auto& r : b.reports) {
        BOOST_TEST_CONTEXT("frame " << r.index) {
            BOOST_REQUIRE(r.index >= 0 && r.index < int(b.frames.size()));
            const ExtractResult ref = model.extract(b.frames[std::size_t(r.index)]);
            std::vector<Feature> expected;
            for (const auto& lr : ref.levels) expected.insert(expected.end(), lr.features.begin(), lr.features.end());
            BOOST_TEST(expected.size() > 500u);
            BOOST_REQUIRE(r.result.features.size() == expected.size());
            int mismatches = 0;
            for (std::size_t i = 0; i < expected.size(); ++i) {
                const Feature &h = r.result.features[i], &e = expected[i];
                const bool same = h.level == e.level && h.x == e.x && h.y == e.y && h.score == e.score &&
                                  h.sin_q == e.sin_q && h.cos_q == e.cos_q && h.descriptor == e.descriptor;
                if (!same && ++mismatches <= 5)
                    BOOST_ERROR("record " << i << ": hw (L" << h.level << " " << h.x << "," << h.y << " s" << h.score
                                          << " " << h.sin_q << "/" << h.cos_q << ") vs model (L" << e.level << " "
                                          << e.x << "," << e.y << " s" << e.score << " " << e.sin_q << "/" << e.cos_q
                                          << ")" << (h.descriptor == e.descriptor ? "" : " descriptor differs"));
            }
            BOOST_TEST(mismatches == 0);
            BOOST_REQUIRE(r.result.features_per_level.size() == ref.levels.size());
            for (std::size_t k = 0; k < ref.levels.size(); ++k) {
                BOOST_TEST(r.result.features_per_level[k] == int(ref.levels[k].features.size()));
                BOOST_TEST(r.result.dropped_per_level[k] == ref.levels[k].dropped);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(latency_covers_the_accelerator_cycles) {
    run_once();
    SocBench& b = bench();
    const double period = 1.0 / b.cfg.accel.clock_hz;
    for (const auto& r : b.reports) {
        BOOST_TEST_CONTEXT("frame " << r.index) {
            const double latency = r.latency_s();
            BOOST_TEST(r.end_s > r.result.interrupt_s);  // the read-back comes after the interrupt
            BOOST_TEST(r.result.cycles > 100000u);
            BOOST_TEST(latency > 0.0);
            BOOST_TEST(latency >= double(r.result.cycles) * period - period);
            // The driver's register traffic around the frame is small next to the frame itself.
            BOOST_TEST(latency <= double(r.result.cycles) * period * 1.5);
        }
    }
    BOOST_TEST(b.soc.orb.control_unit.frames_done() == 3u);
    BOOST_TEST(b.soc.orb.irq.raise_count() >= 3u);
}

BOOST_AUTO_TEST_CASE(two_runs_give_identical_reports) {
    const fs::path tmp = fs::temp_directory_path() / ("orbvp_e2e_" + std::to_string(::getpid()));
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    {
        std::ofstream s(tmp / "three.yaml");
        s << "name: three\nframes:\n  files:\n";
        for (const auto& f : kFrames) s << "    - " << fs::absolute(f).string() << "\n";
    }
    nlohmann::json reports[2];
    for (int i = 0; i < 2; ++i) {
        const fs::path out = tmp / ("out" + std::to_string(i));
        const std::string cmd = std::string(ORBVP_BIN) + " run " + (tmp / "three.yaml").string() + " -o " +
                                out.string() + " > " + (tmp / "log").string() + " 2>&1";
        BOOST_REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, cmd << "\n" << slurp(tmp / "log"));
        reports[i] = nlohmann::json::parse(slurp(out / "report.json"));
        // Decoding the frame files is host time on the decoding thread; the simulation's wall
        // time holds only the part it waited for.
        const double decode = reports[i]["summary"]["frame_decode_ms_per_frame"].get<double>();
        const double wait = reports[i]["summary"]["frame_decode_wait_ms_per_frame"].get<double>();
        BOOST_TEST(decode > 0.0);
        BOOST_TEST(wait >= 0.0);
        BOOST_TEST(wait < reports[i]["summary"]["simulation_ms_per_frame"].get<double>());
        for (const char* host : orbvp::test::host_timing_keys()) reports[i]["summary"].erase(host);
        BOOST_TEST(reports[i]["frames"].size() == 3u);
    }
    BOOST_TEST(reports[0] == reports[1]);
    for (int f = 0; f < 3; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "features/frame_%04d.csv", f);
        const std::string a = slurp(tmp / "out0" / name), b = slurp(tmp / "out1" / name);
        BOOST_TEST(!a.empty());
        BOOST_TEST((a == b), name);
    }
    fs::remove_all(tmp);
}
