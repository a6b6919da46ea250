// Levels streamed through DDR (`input.path=ddr_stream`, `schedule.levels=streamed`) on real
// frames: the features stay the reference model's in LT and AT; LOAD_FRAME and RAM1 are gone,
// the DDR carries each upper level twice more (written back, read again); `orbvp explain` names
// the bus when it cannot keep up; a deeper Input Buffer never slows a frame; and the two
// keys are refused apart, with the ARM extracting or level by level, before simulating; the
// bundled scenarios/streamed.yaml is argued and runs.
#define BOOST_TEST_MODULE test_streamed_cli
#include "tlm/testing/sc_test_main.hpp"

#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

using orbvp::test::features;
using orbvp::test::stall;
using Run = orbvp::test::ReportRun;

namespace {

const orbvp::test::TwoFrameRuns& suite() {
    static const orbvp::test::TwoFrameRuns s("streamed_cli");
    return s;
}

const std::string kStreamed = "--set input.path=ddr_stream --set schedule.levels=streamed";

double cycles(const nlohmann::json& command) {
    return command["end_cycle"].get<double>() - command["start_cycle"].get<double>();
}

void refused(const std::string& name, const std::string& parameters, int line, const std::string& key,
             const std::string& why) {
    orbvp::test::refused_before_simulating(suite().scratch, name, parameters, line, key, why);
}

}  // namespace

BOOST_AUTO_TEST_CASE(streamed_features_are_the_models_in_lt_and_at) {
    for (const std::string style : {"", " --set timing.style=at"}) {
        const Run& r = suite().with(kStreamed + style);
        for (int f = 0; f < 2; ++f) {
            const std::string hw = features(r, f);
            BOOST_TEST(hw.size() > 5000u);
            BOOST_TEST(hw == orbvp::test::extract_features(suite().scratch, f, ""), style << " frame " << f);
        }
    }
    // AT drags the decoupled timelines to each DMA transfer's time a little.
    BOOST_TEST(suite().with(kStreamed + " --set timing.style=at").latency() == suite().with(kStreamed).latency(),
               boost::test_tools::tolerance(0.02));
}

BOOST_AUTO_TEST_CASE(streamed_removes_load_frame_and_ram1) {
    const Run& ddr = suite().with("");
    const Run& st = suite().with(kStreamed);
    for (int f = 0; f < 2; ++f) {
        const auto &load = st.command(f, 0), &ex0 = st.command(f, 1), &rs1 = st.command(f, 2), &ex1 = st.command(f, 3);
        BOOST_TEST(load["command"] == "LOAD_FRAME");
        BOOST_TEST(cycles(load) < 10);  // only armed: EXTRACT 0 streams the frame
        BOOST_TEST(cycles(ddr.command(f, 0)) > 50000);
        BOOST_TEST(ex0["start_cycle"].get<double>() < 10);
        // RESIZE 1 runs beside EXTRACT 0 and level 1 is in DDR before EXTRACT 1 streams it.
        BOOST_TEST(rs1["command"] == "RESIZE");
        BOOST_TEST(rs1["start_cycle"].get<double>() <= ex0["start_cycle"].get<double>() + 10);
        BOOST_TEST(rs1["end_cycle"].get<double>() <= ex1["start_cycle"].get<double>() + 1000);
    }
    // What LOAD_FRAME and RESIZE 1 took is (nearly) gone: at least 80 % of it.
    const double saved_ms = (cycles(ddr.command(0, 0)) + cycles(ddr.command(0, 2))) / 203e3;
    BOOST_TEST(st.latency() < ddr.latency() - 0.8 * saved_ms);
    // No RAM1: its block RAM leaves the total; the Input Buffer's FIFO and the write-back
    // buffer are a few lines; the DMA's stream logic and the tags are a few hundred registers.
    const auto &rd = ddr.report["resources"], &rs = st.report["resources"];
    BOOST_TEST(!rs["blocks"].contains("ram1"));
    BOOST_TEST(!st.report["modules"].contains("ram1"));
    BOOST_TEST(rs["blocks"]["writeback_buffer"]["bram_bytes"] == 2 * 640);
    BOOST_TEST(rs["blocks"]["input_buffer"]["bram_bytes"] == 8 * 640);
    BOOST_TEST(rs["total"]["bram_bytes"].get<double>() == rd["total"]["bram_bytes"].get<double>() -
                                                              rd["blocks"]["ram1"]["bram_bytes"].get<double>() +
                                                              (8 - 2) * 640 + 2 * 640);
    BOOST_TEST(st.registers() > ddr.registers());
    BOOST_TEST(st.registers() < ddr.registers() + 1000);
    // The DDR carries level 1 (533 x 400) once more each way a frame: written back, read again.
    const double level1 = 533.0 * 400;
    BOOST_TEST(st.report["memory"]["ddr_read_bytes"].get<double>() ==
               ddr.report["memory"]["ddr_read_bytes"].get<double>() + 2 * level1);
    BOOST_TEST(st.report["memory"]["ddr_write_bytes"].get<double>() ==
               ddr.report["memory"]["ddr_write_bytes"].get<double>() + 2 * level1);
    BOOST_TEST(st.report["modules"]["dma"]["activity"]["writeback_bytes"].get<double>() == 2 * level1);
    BOOST_TEST(st.energy() < ddr.energy());  // at full rate: the shorter frame's static energy
}

BOOST_AUTO_TEST_CASE(explain_names_the_bus_when_it_cannot_keep_up) {
    // At 10 MHz the bus moves 80 MB/s: a VGA line in 8 us, slower than FAST takes it (3.2 us).
    const Run& slow = suite().with(kStreamed + " --set bus.clock_hz=10e6");
    BOOST_TEST(slow.command(0, 1)["bound_by"] == "bus");
    BOOST_TEST(stall(slow, "feature_detection", "bus") >
               100 * stall(suite().with(kStreamed), "feature_detection", "bus"));
    BOOST_TEST(stall(slow, "resize", "writeback_buffer") > 0);
    const auto r = orbvp::test::run_program(ORBVP_BIN, "explain " + slow.dir, suite().scratch);
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(r.out.find("| EXTRACT 0 |") != std::string::npos, r.out);
    BOOST_TEST(r.out.find("| bus |") != std::string::npos, r.out);
    BOOST_TEST(r.out.find("| feature_detection | bus |") != std::string::npos, r.out);
    BOOST_TEST(r.out.find("| resize | writeback_buffer |") != std::string::npos, r.out);
    // With byte-wide RAM ports the DMA's writes into the Input Buffer make lines late too.
    const Run& narrow = suite().with(kStreamed + " --set ram.port_bytes=1");
    BOOST_TEST(stall(narrow, "feature_detection", "input_buffer") >
               10 * stall(suite().with(kStreamed), "feature_detection", "input_buffer") + 100000);
}

BOOST_AUTO_TEST_CASE(a_deeper_input_buffer_never_slows_a_frame) {
    const Run& four = suite().with(kStreamed + " --set stream.buffer_lines=4");
    const Run& eight = suite().with(kStreamed);
    const Run& deep = suite().with(kStreamed + " --set stream.buffer_lines=32");
    BOOST_TEST(eight.latency() <= four.latency());
    BOOST_TEST(deep.latency() <= eight.latency());
    BOOST_TEST(features(four, 0) == features(deep, 0));
}

// scenarios/streamed.yaml: every parameter argued in a comment (a source or an assumption); it
// runs with the reference model's features and beats the paper's structure at the same frames.
BOOST_AUTO_TEST_CASE(streamed_scenario_is_argued_and_runs) {
    static const std::regex source("paper|Vitis Vision|Stratix V|eSLAM|TUM|OpenCV|assumption");
    BOOST_TEST(orbvp::test::argued_parameters("scenarios/streamed.yaml", source) >= 15);
    const Run& streamed = orbvp::test::run_once(suite().scratch, "scenarios/streamed.yaml", "--set frames.count=1");
    const Run& paper = orbvp::test::run_once(suite().scratch, "scenarios/fang2017.yaml", "--set frames.count=1");
    BOOST_TEST(streamed.report.at("frames").at(0).at("status") == "ok");
    std::string sets;
    for (const char* k :
         {"pyramid.levels", "pyramid.scale", "fast.threshold", "orientation.word_length", "descriptor.rotation"}) {
        const nlohmann::json& v = streamed.report.at("parameters").at(k);
        sets += std::string(" --set ") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
    }
    BOOST_TEST(features(streamed, 0) == orbvp::test::extract_features(suite().scratch, 0, sets));
    BOOST_TEST(streamed.latency() < 0.5 * paper.latency());
    BOOST_TEST(streamed.report.at("resources").at("total").at("bram_bytes").get<double>() <
               0.3 * paper.report.at("resources").at("total").at("bram_bytes").get<double>());
}

BOOST_AUTO_TEST_CASE(streamed_without_ddr_stream_is_refused) {
    refused("st_ram1", "  schedule.levels: streamed\n", 5, "schedule.levels", "input.path=ddr_stream");
}

BOOST_AUTO_TEST_CASE(ddr_stream_without_streamed_is_refused) {
    refused("st_seq", "  input.path: ddr_stream\n  schedule.levels: overlapped\n", 5, "input.path",
            "schedule.levels=streamed");
}

BOOST_AUTO_TEST_CASE(streamed_without_the_accelerator_is_refused) {
    refused("st_arm", "  extractor.engine: arm\n  schedule.levels: streamed\n  input.path: ddr_stream\n", 6,
            "schedule.levels", "extractor.engine=arm");
}

BOOST_AUTO_TEST_CASE(streamed_driven_level_by_level_is_refused) {
    refused("st_per_level", "  input.path: ddr_stream\n  schedule.levels: streamed\n  driver.mode: per_level\n", 7,
            "driver.mode", "driver.mode=command_list");
}

BOOST_AUTO_TEST_CASE(an_input_buffer_too_small_for_the_stream_is_refused) {
    refused("st_small", "  input.path: ddr_stream\n  schedule.levels: streamed\n  stream.buffer_lines: 3\n", 7,
            "stream.buffer_lines", "4");
}
