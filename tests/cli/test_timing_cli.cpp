// Every cycle explained, as a user sees it: report.json's frames[].commands and
// modules.<block>.stall_cycles_by_cause on real frames, `orbvp explain` on that report, RAM1
// port contention (`ram1.ports`) and the parallel descriptor engines - each alternative with the
// features bit-identical to the default.
#define BOOST_TEST_MODULE test_timing_cli
#include "tlm/testing/sc_test_main.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

namespace fs = std::filesystem;
using orbvp::test::features;
using orbvp::test::slurp;
using orbvp::test::stall;
using Run = orbvp::test::ReportRun;

namespace {

// scenarios/fang2017.yaml's mean latency as docs/timing.md reports it.
constexpr double kFang2017LatencyMs = 10.42;

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("timing_cli");
    return t;
}

orbvp::test::CliRun orbvp_cli(const std::string& args) { return orbvp::test::run_program(ORBVP_BIN, args, tmp()); }

// Two real VGA frames of the default scenario's sequence.
std::string scenario() {
    static const std::string path =
        orbvp::test::tum_scenario(tmp(), "two_frames.yaml", "two", 2, "parameters:\n  clock.hz: 203e6\n");
    return path;
}

// `orbvp run` of the two frames with `sets`, once per distinct set.
const Run& run_with(const std::string& sets) { return orbvp::test::run_once(tmp(), scenario(), sets); }

}  // namespace

BOOST_AUTO_TEST_CASE(commands_cover_the_frame_in_order) {
    const Run& r = run_with("");
    const std::set<std::string> causes = {
        "detection", "gaussian", "descriptor_hold", "output_buffer", "ram1_port",   "ram3_port",
        "bus",       "ddr",      "resize",          "control_unit",  "input_buffer"};
    for (const auto& f : r.report["frames"]) {
        const auto& cmds = f["commands"];
        BOOST_TEST_REQUIRE(cmds.size() == 5u);
        const char* expected[] = {"LOAD_FRAME", "EXTRACT", "RESIZE", "EXTRACT", "SIGNAL"};
        const int levels[] = {0, 0, 1, 1, 0};
        std::uint64_t previous_end = 0;
        for (std::size_t k = 0; k < cmds.size(); ++k) {
            BOOST_TEST(cmds[k]["command"] == expected[k]);
            BOOST_TEST(cmds[k]["level"] == levels[k]);
            const auto s = cmds[k]["start_cycle"].get<std::uint64_t>(), e = cmds[k]["end_cycle"].get<std::uint64_t>();
            BOOST_TEST(s >= previous_end);  // the sequential schedule: one command after the other
            BOOST_TEST(e > s);
            previous_end = e;
            BOOST_TEST(causes.count(cmds[k]["bound_by"].get<std::string>()) == 1u, cmds[k].dump());
        }
        // The commands account for the frame to the fetch of the END word.
        const auto frame_cycles = f["accelerator_cycles"].get<std::uint64_t>();
        BOOST_TEST(previous_end <= frame_cycles);
        BOOST_TEST(frame_cycles - previous_end < 10u);
        // The frame's bursts end halfway through LOAD_FRAME (see below); each level's
        // extraction is bound by the Gaussian stream (detection runs ahead of it).
        BOOST_TEST(cmds[0]["bound_by"] == "input_buffer");
        BOOST_TEST(cmds[1]["bound_by"] == "gaussian");
        BOOST_TEST(cmds[2]["bound_by"] == "resize");
    }
}

// The frame streams from DDR with bursts in flight at the 8-byte, 200 MHz bus's 1.6 GB/s (the
// DDR gives 6.4 GB/s): 38400 data beats, 81 accelerator cycles a line. Each line then goes to
// the Input Buffer and from it to RAM1, 1 + 80 cycles each at 8 bytes a cycle: 162 cycles a line,
// so the on-chip writes set LOAD_FRAME's end, not the bus. With 32-byte ports they take 42 and
// the bus bounds it again.
BOOST_AUTO_TEST_CASE(load_frame_is_bound_by_what_ends_it) {
    const double bus_cycles = 307200 / 8 * 203e6 / 200e6;
    const Run& r = run_with("");
    const auto& load = r.command(0, 0);
    const double cycles = load["end_cycle"].get<double>() - load["start_cycle"].get<double>();
    BOOST_TEST(cycles > 1.8 * bus_cycles);
    BOOST_TEST(cycles == 480 * 2 * (1 + 640 / 8), boost::test_tools::tolerance(0.01));
    BOOST_TEST(load["bound_by"] == "input_buffer");
    // Per frame, the writes' excess over the bursts is the DMA's input_buffer and ram1_port stalls.
    const double frames = double(r.report["frames"].size());
    BOOST_TEST(stall(r, "dma", "input_buffer") + stall(r, "dma", "ram1_port") == frames * (cycles - bus_cycles),
               boost::test_tools::tolerance(0.03));

    const Run& wide = run_with("--set ram.port_bytes=32");
    const auto& fast = wide.command(0, 0);
    BOOST_TEST(fast["bound_by"] == "bus");
    BOOST_TEST(fast["end_cycle"].get<double>() - fast["start_cycle"].get<double>() == bus_cycles,
               boost::test_tools::tolerance(0.03));
}

// The bus has its own clock (bus.clock_hz): the DMA's beats take bus cycles, and the
// accelerator counts them in its own. With on-chip writes fast enough (32-byte ports) the frame's
// 38400 beats set LOAD_FRAME: 38400 cycles at equal clocks, twice that with the bus at half the
// accelerator's clock; either way the bus bounds it and the DDR's share stays its latency.
BOOST_AUTO_TEST_CASE(dma_beats_take_bus_cycles) {
    for (const double bus_hz : {100e6, 200e6}) {
        BOOST_TEST_CONTEXT("bus.clock_hz " << bus_hz) {
            const Run& r =
                run_with("--set clock.hz=200e6 --set ram.port_bytes=32 --set bus.clock_hz=" + std::to_string(bus_hz));
            const auto& load = r.command(0, 0);
            const double cycles = load["end_cycle"].get<double>() - load["start_cycle"].get<double>();
            BOOST_TEST(cycles == 38400 * 200e6 / bus_hz, boost::test_tools::tolerance(0.02));
            BOOST_TEST(load["bound_by"] == "bus");
            const double frames = double(r.report["frames"].size());
            BOOST_TEST(stall(r, "dma", "ddr") / frames < 0.02 * cycles);
        }
    }
}

BOOST_AUTO_TEST_CASE(every_block_reports_its_stalls_by_cause) {
    const Run& r = run_with("");
    for (const char* block : {"dma", "resize", "feature_detection", "orientation", "gaussian", "descriptor"}) {
        BOOST_TEST_CONTEXT(block) {
            const auto& m = r.report["modules"][block];
            BOOST_TEST_REQUIRE(m.contains("stall_cycles_by_cause"));
            double sum = 0;
            for (const auto& [cause, v] : m["stall_cycles_by_cause"].items()) sum += v.get<double>();
            BOOST_TEST(sum == m["stall_cycles"].get<double>());
        }
    }
    // The synchronized hold is one descriptor (256 tests / 8 + descriptor.latency_cycles) per feature.
    double records = 0;
    for (const auto& f : r.report["frames"])
        for (const auto& n : f["features_per_level"]) records += n.get<double>();
    const auto& params = r.report["parameters"];
    BOOST_TEST(params["descriptor.tests_per_cycle"] == 8);
    BOOST_TEST(stall(r, "gaussian", "descriptor_hold") ==
               records * (256 / 8 + params["descriptor.latency_cycles"].get<double>()));
    // The DMA waits for the DDR on every burst; RAM1's two ports serve two users without a conflict.
    BOOST_TEST(stall(r, "dma", "ddr") > 0);
    BOOST_TEST(r.report["modules"]["ram1"]["port_conflicts"] == 0);
}

BOOST_AUTO_TEST_CASE(one_ram1_port_costs_cycles_and_is_counted) {
    // Byte-wide ports: a line takes as long to read as to stream, so detection's LB1 fill and
    // the Gaussian's LB2 fill cannot share one port without waiting.
    const Run& two = run_with("--set ram.port_bytes=1");
    const Run& one = run_with("--set ram.port_bytes=1 --set ram1.ports=1");
    BOOST_TEST(two.report["modules"]["ram1"]["port_conflicts"] == 0);
    BOOST_TEST(one.report["modules"]["ram1"]["ports"] == 1);
    BOOST_TEST(one.report["modules"]["ram1"]["port_conflicts"].get<double>() > 100);
    BOOST_TEST(one.report["modules"]["ram1"]["port_conflict_cycles"].get<double>() > 1000);
    BOOST_TEST(one.report["summary"]["latency_ms"].get<double>() > two.report["summary"]["latency_ms"].get<double>());
    BOOST_TEST(stall(one, "resize", "ram1_port") + stall(one, "gaussian", "ram1_port") +
                   stall(one, "feature_detection", "ram1_port") >
               0);
    for (int i = 0; i < 2; ++i) BOOST_TEST(features(one, i) == features(two, i));
}

BOOST_AUTO_TEST_CASE(parallel_descriptor_engines_shorten_the_hold) {
    const Run& one = run_with("");
    const Run& four = run_with("--set descriptor.engines=4");
    BOOST_TEST(stall(four, "gaussian", "descriptor_hold") < 0.5 * stall(one, "gaussian", "descriptor_hold"));
    BOOST_TEST(four.report["summary"]["latency_ms"].get<double>() < one.report["summary"]["latency_ms"].get<double>());
    // More RB3 read ports cost ALUTs (one multiplexer each).
    BOOST_TEST(four.report["resources"]["blocks"]["descriptor"]["aluts"].get<double>() >
               one.report["resources"]["blocks"]["descriptor"]["aluts"].get<double>());
    for (int i = 0; i < 2; ++i) BOOST_TEST(features(four, i) == features(one, i));
}

BOOST_AUTO_TEST_CASE(engines_beyond_rb3_ports_are_refused_before_simulating) {
    const std::string sc = tmp() / "engines.yaml";
    std::ofstream(sc) << "frames:\n  folder: " << fs::absolute("scenarios/frames/tum_fr3_office").string()
                      << "\n  count: 1\nparameters:\n  descriptor.rb3_read_ports: 16\n  descriptor.engines: 2\n";
    const std::string out = tmp() / "out_engines";
    const auto r = orbvp_cli("run " + sc + " -o " + out);
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find(sc + ":6") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("descriptor.engines") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(explain_prints_the_latency_budget) {
    const Run& r = run_with("");
    const auto e = orbvp_cli("explain " + r.dir);
    BOOST_TEST_REQUIRE(e.code == 0, e.output());
    for (const char* row : {"| LOAD_FRAME |", "| EXTRACT 0 |", "| RESIZE 1 |", "| EXTRACT 1 |", "| SIGNAL |",
                            "| frame |", "| gaussian | descriptor_hold |", "| dma | ddr |"})
        BOOST_TEST(e.out.find(row) != std::string::npos, row);
    // The shares of a sequential schedule add up to the frame.
    double share = 0;
    std::istringstream lines(e.out);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("| LOAD_FRAME", 0) && line.rfind("| EXTRACT", 0) && line.rfind("| RESIZE", 0) &&
            line.rfind("| SIGNAL", 0))
            continue;
        const auto pct = line.find(" %");
        const auto bar = line.rfind("| ", pct);
        share += std::stod(line.substr(bar + 2, pct - bar - 2));
    }
    BOOST_TEST(share == 100.0, boost::test_tools::tolerance(0.5));
}

// --json: the rows of the Markdown tables, under the same keys, with the frame as their total.
BOOST_AUTO_TEST_CASE(explain_json_has_the_markdown_rows) {
    const Run& r = run_with("");
    const auto md = orbvp_cli("explain " + r.dir);
    const auto js = orbvp_cli("explain " + r.dir + " --json");
    BOOST_TEST_REQUIRE(js.code == 0, js.output());
    const nlohmann::json e = nlohmann::json::parse(js.out);
    BOOST_TEST(e["frames"] == 2);
    BOOST_TEST(e["clock_hz"].get<double>() == 203e6);
    BOOST_TEST_REQUIRE(e["commands"].size() == 5u);
    double share = 0, cycles = 0;
    for (const auto& c : e["commands"]) {
        share += c["share_pct"].get<double>();
        const std::string name = c["level"].is_null() ? c["command"].get<std::string>()
                                                      : c["command"].get<std::string>() + " " + c["level"].dump();
        char line[160];
        std::snprintf(line, sizeof line, "| %s | %.0f | %.0f | %.3f | %.1f %% | %s |", name.c_str(),
                      c["start_cycle"].get<double>(), c["cycles"].get<double>(), c["ms"].get<double>(),
                      c["share_pct"].get<double>(), c["bound_by"].get<std::string>().c_str());
        BOOST_TEST(md.out.find(line) != std::string::npos, line);
        cycles = std::max(cycles, c["start_cycle"].get<double>() + c["cycles"].get<double>());
    }
    BOOST_TEST(share == 100.0, boost::test_tools::tolerance(0.5));
    BOOST_TEST(e["frame"]["cycles"].get<double>() == e["frame_cycles"].get<double>());
    BOOST_TEST(e["frame_cycles"].get<double>() >= cycles - 0.5);
    BOOST_TEST(e["frame_ms"].get<double>() == e["frame_cycles"].get<double>() * 1e3 / 203e6,
               boost::test_tools::tolerance(1e-9));
    bool dma_ddr = false;
    for (const auto& s : e["stalls"]) {
        dma_ddr |= s["block"] == "dma" && s["cause"] == "ddr";
        BOOST_TEST(s["cycles_per_frame"].get<double>() ==
                       stall(r, s["block"].get<std::string>(), s["cause"].get<std::string>()) / 2.0,
                   boost::test_tools::tolerance(1e-9));
    }
    BOOST_TEST(dma_ddr);
    BOOST_TEST(orbvp_cli("explain " + tmp() / "no_such_run --json").code == 2);
}

BOOST_AUTO_TEST_CASE(explain_refuses_what_is_not_a_run) {
    const auto missing = orbvp_cli("explain " + tmp() / "no_such_run");
    BOOST_TEST(missing.code == 2);
    BOOST_TEST(missing.err.find("no_such_run/report.json") != std::string::npos, missing.err);
    fs::create_directories(tmp().dir / "broken");
    std::ofstream(tmp() / "broken/report.json") << "{\"frames\": [{\"latency_ms\": 1}], \"parameters\": {\"clock.hz\": "
                                                   "1e8}}";
    const auto broken = orbvp_cli("explain " + tmp() / "broken");
    BOOST_TEST(broken.code == 2);
    BOOST_TEST(broken.err.find("frames[0].commands: missing") != std::string::npos, broken.err);
}

// scenarios/fang2017.yaml: every parameter has its source in a comment (the paper, a public
// design, or the one calibrated unknown - of which there is none), only those keys, and the
// result stays where docs/timing.md says it is: short of the paper's 14.8 ms, with the gap shown.
BOOST_AUTO_TEST_CASE(fang2017_scenario_is_sourced_and_its_result_pinned) {
    std::ifstream in("scenarios/fang2017.yaml");
    BOOST_TEST_REQUIRE(bool(in));
    const std::set<std::string> allowed = {"clock.hz",
                                           "pyramid.levels",
                                           "pyramid.scale",
                                           "orientation.word_length",
                                           "descriptor.pattern_region",
                                           "descriptor.engines",
                                           "descriptor.tests_per_cycle",
                                           "pipeline.pixels_per_clock",
                                           "ram.port_bytes",
                                           "ram1.ports",
                                           "fast.threshold",
                                           "output.path",
                                           "input.path"};
    std::set<std::string> keys;
    int calibrated = 0;
    bool in_parameters = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("parameters:", 0) == 0) {
            in_parameters = true;
            continue;
        }
        if (!in_parameters || line.rfind("  ", 0) != 0) continue;
        const std::string key = line.substr(2, line.find(':') - 2);
        keys.insert(key);
        const auto hash = line.find('#');
        BOOST_TEST_REQUIRE(hash != std::string::npos, key + " has no source comment");
        const std::string why = line.substr(hash);
        calibrated += why.find("calibrated unknown") != std::string::npos;
        BOOST_TEST((why.find("paper") != std::string::npos || why.find("Vitis Vision") != std::string::npos ||
                    why.find("Stratix V") != std::string::npos || why.find("calibrated unknown") != std::string::npos),
                   key + ": " + why);
    }
    BOOST_TEST(keys == allowed, boost::test_tools::per_element());
    BOOST_TEST(calibrated <= 1);

    const std::string out = tmp() / "out_fang2017";
    const auto r = orbvp_cli("run scenarios/fang2017.yaml -o " + out);
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    const auto report = nlohmann::json::parse(slurp(out + "/report.json"));
    const double latency = report["summary"]["latency_ms"].get<double>();
    BOOST_TEST(latency == kFang2017LatencyMs, boost::test_tools::tolerance(0.01));
    BOOST_TEST(latency < 0.95 * 14.8);  // the gap docs/timing.md reports
    // Where the cycles go: a pixel per port per clock makes RESIZE wait for RAM1, the serial
    // descriptor holds the synchronized stages for 262 cycles a feature.
    const auto& cmds = report["frames"][0]["commands"];
    BOOST_TEST(cmds[0]["bound_by"] == "input_buffer");  // a byte a cycle into the Input Buffer, then RAM1
    BOOST_TEST(cmds[2]["bound_by"] == "ram1_port");
    BOOST_TEST(stall(Run{out, report}, "gaussian", "descriptor_hold") > 3e6);
}
