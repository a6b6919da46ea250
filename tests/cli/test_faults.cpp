// Faults the driver must survive, on the default scenario's 8 real TUM frames: a DMA burst
// answered with an error (fault.dma_error_frame), a lost completion interrupt
// (fault.irq_drop_frame) and a camera overrun (fault.camera_overrun_frame). For each: the frame
// is marked in report.json (frames[].status, frames[].fault), the summary counts it, the driver
// reset the accelerator and went on, and every other frame's features are byte-identical to a
// run without faults. Bad fault values are refused before simulating (exit 2, nothing written).
#define BOOST_TEST_MODULE test_faults
#include "tlm/testing/sc_test_main.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("faults");
    return t;
}

orbvp::test::CliRun run(const std::string& args) { return orbvp::test::run_program(ORBVP_BIN, args, tmp()); }

std::string csv_name(int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.csv", frame);
    return name;
}

nlohmann::json report(const fs::path& out) { return nlohmann::json::parse(orbvp::test::slurp(out / "report.json")); }

// A run of the default scenario with `sets`; its OUTDIR.
fs::path run_default(const std::string& tag, const std::string& sets) {
    const fs::path out = tmp().dir / tag;
    const orbvp::test::CliRun r = run("run scenarios/default.yaml -o " + out.string() + sets);
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    return out;
}

// The runs without faults, once per timing style.
const fs::path& baseline(const std::string& style) {
    static std::map<std::string, fs::path> runs;
    if (!runs.count(style)) runs[style] = run_default("base_" + style, " --set timing.style=" + style);
    return runs[style];
}

// Every frame but those in `faulty` has the baseline's features, byte for byte, and status ok.
void other_frames_identical(const fs::path& out, const fs::path& base, const std::vector<int>& faulty) {
    const nlohmann::json rep = report(out), ref = report(base);
    BOOST_TEST_REQUIRE(rep["frames"].size() == 8u);
    for (int i = 0; i < 8; ++i) {
        BOOST_TEST_CONTEXT("frame " << i) {
            if (std::find(faulty.begin(), faulty.end(), i) != faulty.end()) {
                BOOST_TEST(!fs::exists(out / "features" / csv_name(i)));  // no features from a failed frame
                continue;
            }
            BOOST_TEST(rep["frames"][i]["status"] == "ok");
            BOOST_TEST(orbvp::test::slurp(out / "features" / csv_name(i)) ==
                       orbvp::test::slurp(base / "features" / csv_name(i)));
            BOOST_TEST(rep["frames"][i]["accelerator_cycles"] == ref["frames"][i]["accelerator_cycles"]);
        }
    }
}

void expect_counts(const nlohmann::json& faults, int error, int timeout, int dropped) {
    BOOST_TEST(faults["error"] == error);
    BOOST_TEST(faults["timeout"] == timeout);
    BOOST_TEST(faults["dropped"] == dropped);
    BOOST_TEST(faults["frames"] == error + timeout + dropped);
}

}  // namespace

BOOST_AUTO_TEST_CASE(no_faults_every_frame_ok) {
    const nlohmann::json rep = report(baseline("lt"));
    for (const auto& f : rep["frames"]) {
        BOOST_TEST(f["status"] == "ok");
        BOOST_TEST(!f.contains("fault"));
    }
    expect_counts(rep["summary"]["faults"], 0, 0, 0);
    BOOST_TEST(rep["summary"]["faults"]["injected"]["dma_error"] == 0);
}

// The DDR answers one LOAD_FRAME burst with an error response: ERROR_CODE 8 with STATUS.ERROR,
// the interrupt once the frame has stopped (halfway through LOAD_FRAME), then SOFT_RESET.
BOOST_AUTO_TEST_CASE(dma_error_frame) {
    const fs::path out = tmp().dir / "dma_error";
    const orbvp::test::CliRun r =
        run("run scenarios/default.yaml -o " + out.string() + " --set fault.dma_error_frame=3");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    BOOST_TEST(r.out.find("1 fault: 1 error") != std::string::npos, r.out);
    const nlohmann::json rep = report(out), ref = report(baseline("lt"));
    const nlohmann::json& f = rep["frames"][3];
    BOOST_TEST(f["status"] == "error");
    BOOST_TEST(f["fault"]["error_code"] == 8);
    BOOST_TEST(f["fault"]["error"] == "bus error");
    BOOST_TEST(f["fault"]["interrupt"] == true);
    BOOST_TEST(f["fault"]["status_register"] == 4);  // ERROR, not DONE
    BOOST_TEST(f["fault"]["recovery"] == "SOFT_RESET");
    BOOST_TEST(f["commands"].size() == 1u);  // the frame stopped in LOAD_FRAME
    BOOST_TEST(f["commands"][0]["command"] == "LOAD_FRAME");
    const std::uint64_t full_load = ref["frames"][3]["commands"][0]["end_cycle"].get<std::uint64_t>() -
                                    ref["frames"][3]["commands"][0]["start_cycle"].get<std::uint64_t>();
    BOOST_TEST(f["accelerator_cycles"].get<std::uint64_t>() < full_load);  // the counters are this frame's
    BOOST_TEST(f["accelerator_cycles"].get<std::uint64_t>() > full_load / 4);
    expect_counts(rep["summary"]["faults"], 1, 0, 0);
    BOOST_TEST(rep["summary"]["faults"]["injected"]["dma_error"] == 1);
    other_frames_identical(out, baseline("lt"), {3});
    // orbvp explain budgets the good frames only.
    const orbvp::test::CliRun e = run("explain " + out.string());
    BOOST_TEST(e.code == 0, e.output());
    BOOST_TEST(e.out.find(": 7 frames, clock") != std::string::npos, e.out);
}

// The completion interrupt is lost: the driver's wait ends after driver.irq_timeout_ms, STATUS
// says the frame was DONE; the driver resets and the next frame is good.
BOOST_AUTO_TEST_CASE(irq_drop_frame) {
    const fs::path out = run_default("irq_drop", " --set fault.irq_drop_frame=5 --set driver.irq_timeout_ms=20");
    const nlohmann::json rep = report(out);
    const nlohmann::json& f = rep["frames"][5];
    BOOST_TEST(f["status"] == "timeout");
    BOOST_TEST(f["fault"]["interrupt"] == false);
    BOOST_TEST(f["fault"]["status_register"] == 2);  // DONE: the hardware finished, only the interrupt was lost
    BOOST_TEST(f["latency_ms"].get<double>() == 20.0, boost::test_tools::tolerance(1e-3));
    expect_counts(rep["summary"]["faults"], 0, 1, 0);
    BOOST_TEST(rep["summary"]["faults"]["injected"]["irq_drop"] == 1);
    // The mean latency is the good frames': the timeout does not count as one.
    BOOST_TEST(rep["summary"]["latency_ms"].get<double>() < 5.0);
    other_frames_identical(out, baseline("lt"), {5});
}

// The camera writes its next image into the buffer the accelerator is reading; it counts the
// overrun (OVERRUNS), the driver sees it after the frame and drops the frame.
BOOST_AUTO_TEST_CASE(camera_overrun_frame) {
    const fs::path out = run_default("overrun", " --set fault.camera_overrun_frame=2");
    const nlohmann::json rep = report(out);
    BOOST_TEST(rep["frames"][2]["status"] == "dropped");
    BOOST_TEST(rep["frames"][2]["fault"]["error_code"] == 0);
    expect_counts(rep["summary"]["faults"], 0, 0, 1);
    BOOST_TEST(rep["summary"]["faults"]["injected"]["camera_overrun"] == 1);
    other_frames_identical(out, baseline("lt"), {2});
}

// All three in one approximately-timed run, the overrun on the last frame (after the camera's
// last delivery), and a lost interrupt right after a bus error.
BOOST_AUTO_TEST_CASE(all_faults_approximately_timed) {
    const fs::path out = run_default("all_at",
                                     " --set timing.style=at --set fault.dma_error_frame=1"
                                     " --set fault.irq_drop_frame=2 --set fault.camera_overrun_frame=7");
    const nlohmann::json rep = report(out);
    BOOST_TEST(rep["frames"][1]["status"] == "error");
    BOOST_TEST(rep["frames"][2]["status"] == "timeout");
    BOOST_TEST(rep["frames"][7]["status"] == "dropped");
    expect_counts(rep["summary"]["faults"], 1, 1, 1);
    other_frames_identical(out, baseline("at"), {1, 2, 7});
}

// Bad fault values: exit 2 before simulating, the message names the key and what was expected,
// no OUTDIR.
BOOST_AUTO_TEST_CASE(bad_fault_values) {
    auto refused = [](const std::string& what, const std::string& args, const std::string& needle) {
        BOOST_TEST_CONTEXT(what) {
            const fs::path out = tmp().dir / ("bad_" + what);
            const orbvp::test::CliRun r = run("run scenarios/default.yaml -o " + out.string() + args);
            BOOST_TEST(r.code == 2);
            BOOST_TEST(r.err.find(needle) != std::string::npos, r.err);
            BOOST_TEST(r.out.find("simulated") == std::string::npos);
            BOOST_TEST(!fs::exists(out));
        }
    };
    refused("beyond_frames", " --set fault.dma_error_frame=8",
            "'fault.dma_error_frame' = '8': expected a frame of the scenario, 0..7");
    refused("negative", " --set fault.irq_drop_frame=-2", "fault.irq_drop_frame");
    refused("not_a_number", " --set fault.camera_overrun_frame=last", "fault.camera_overrun_frame");
    refused("software_orb", " --set extractor.engine=arm --set fault.irq_drop_frame=0",
            "expected -1 with extractor.engine=arm");
    refused("timeout_zero", " --set driver.irq_timeout_ms=0", "driver.irq_timeout_ms");
    // In a scenario file: file:line of the value.
    const fs::path sc = tmp().dir / "fault_scenario.yaml";
    std::ofstream(sc) << "frames:\n  folder: " << fs::absolute("scenarios/frames/tum_fr3_office").string()
                      << "\n  count: 2\nparameters:\n  fault.dma_error_frame: 2\n";
    const fs::path out = tmp().dir / "bad_in_file";
    const orbvp::test::CliRun r = run("run " + sc.string() + " -o " + out.string());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("fault_scenario.yaml:5") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("0..1") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(out));
}

// A timeout too short for the frames is not a lost interrupt: every frame is marked timeout
// with STATUS.BUSY (no stale counters from the frame before), the driver's reset stops each one,
// and orbvp warns that driver.irq_timeout_ms is too short.
BOOST_AUTO_TEST_CASE(timeout_shorter_than_a_frame) {
    const fs::path out = tmp().dir / "short_timeout";
    const orbvp::test::CliRun r =
        run("run scenarios/default.yaml -o " + out.string() + " --set driver.irq_timeout_ms=2");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    BOOST_TEST(r.err.find("driver.irq_timeout_ms (2) is shorter than the frame takes") != std::string::npos, r.err);
    const nlohmann::json rep = report(out);
    expect_counts(rep["summary"]["faults"], 0, 8, 0);
    for (const auto& f : rep["frames"]) {
        BOOST_TEST(f["status"] == "timeout");
        BOOST_TEST((f["fault"]["status_register"].get<int>() & 1) == 1);  // BUSY
        BOOST_TEST(f["accelerator_cycles"] == 0);
    }
    BOOST_TEST(!fs::exists(out / "features" / csv_name(0)));
}
