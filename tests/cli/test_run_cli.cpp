// `orbvp run` as a user runs it: the default scenario's outputs, and bad scenarios refused with
// exit 2, a message naming file:line and the key, and no output folder.
#define BOOST_TEST_MODULE test_run_cli
#include "tlm/testing/sc_test_main.hpp"

#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using orbvp::test::slurp;

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("run_cli");
    return t;
}

struct Result {
    int code;
    std::string output;  // stdout and stderr
};
Result run(const std::string& args) {
    const orbvp::test::CliRun r = orbvp::test::run_program(ORBVP_BIN, args, tmp());
    return {r.code, r.output()};
}

std::string frame(int i) { return orbvp::test::bundled_frame(std::size_t(i)); }

fs::path write_scenario(const std::string& name, const std::string& text) {
    const fs::path p = tmp().dir / name;
    std::ofstream(p) << text;
    return p;
}

std::string one_frame() { return "frames:\n  files:\n    - " + frame(0) + "\n"; }

// A bad scenario: exit 2, the message names `file:line` and `needle`, and no OUTDIR appears.
void expect_refused(const std::string& what, const std::string& text, int line, const std::string& needle,
                    const std::string& extra = "") {
    BOOST_TEST_CONTEXT(what) {
        const fs::path sc = write_scenario(what + ".yaml", text);
        const fs::path out = tmp().dir / ("out_" + what);
        const Result r = run("run " + sc.string() + " -o " + out.string() + extra);
        BOOST_TEST(r.code == 2);
        BOOST_TEST_INFO("output: " << r.output);
        if (line > 0)
            BOOST_TEST(r.output.find(sc.filename().string() + ":" + std::to_string(line)) != std::string::npos);
        BOOST_TEST_INFO("output: " << r.output);
        BOOST_TEST(r.output.find(needle) != std::string::npos);
        BOOST_TEST(!fs::exists(out));
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_scenario) {
    const fs::path out = tmp().dir / "default_out";
    const Result r = run("run scenarios/default.yaml -o " + out.string());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output);
    for (int i = 0; i < 8; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.csv", i);
        BOOST_TEST(fs::is_regular_file(out / "features" / name), name);
    }
    BOOST_TEST(!fs::exists(out / "features" / "frame_0008.csv"));
    const std::string csv = slurp(out / "features" / "frame_0000.csv");
    BOOST_TEST(csv.rfind("level,x,y,x0,y0,score,angle_deg,descriptor\n", 0) == 0u);
    const auto rep = nlohmann::json::parse(slurp(out / "report.json"));
    for (const char* k : {"latency_ms", "throughput_fps", "energy_per_frame_mj", "avg_power_w"}) {
        BOOST_TEST_CONTEXT(k) {
            BOOST_REQUIRE(rep["summary"].contains(k));
            BOOST_TEST(rep["summary"][k].get<double>() > 0.0);
        }
    }
    BOOST_TEST(rep["summary"]["frames"].get<int>() == 8);
    // The front end's CPU time: features x cycles + distances x cycles at cpu.clock_hz.
    const auto& f1 = rep["frames"][1];
    const double expected_ms =
        (150.0 * f1["features_per_level"][0].get<double>() + 150.0 * f1["features_per_level"][1].get<double>() +
         12.0 * f1["descriptor_distances"].get<double>()) /
        2.26e9 * 1e3;
    BOOST_TEST(f1["descriptor_distances"].get<double>() > 1000.0);
    BOOST_TEST(std::fabs(f1["tracking_ms"].get<double>() - expected_ms) < 0.002);
    BOOST_REQUIRE(rep["frames"].size() == 8u);
    for (int i = 0; i < 8; ++i) {
        const std::string src = rep["frames"][i]["source"].get<std::string>();
        BOOST_TEST(src.find("tum_fr3_office") != std::string::npos);
        BOOST_TEST(src.find(fs::path(frame(i)).filename().string()) != std::string::npos);
    }
    for (const char* k : {"aluts", "registers", "bram_bytes", "dsps"}) {
        BOOST_TEST_CONTEXT(k) {
            BOOST_REQUIRE(rep["resources"]["total"].contains(k));
            BOOST_TEST(rep["resources"]["total"][k].get<double>() > 0.0);
        }
    }
    // The waveform really holds the handshakes, with changes in it.
    const std::string vcd = slurp(out / "trace.vcd");
    for (const char* signal : {"$scope module orb $end\n$var wire 1 ! irq $end\n$var wire 1 \" busy $end\n",
                               "$scope module camera $end\n", " irq $end\n"})
        BOOST_TEST(vcd.find(signal) != std::string::npos, signal);
    BOOST_TEST(std::count(vcd.begin(), vcd.end(), '#') > 30);
    BOOST_REQUIRE(rep["parameters"].contains("fast.threshold"));
    BOOST_TEST(rep["parameters"]["fast.threshold"].dump() == "20");
    BOOST_TEST(rep["parameters"]["pyramid.levels"].dump() == "2");
}

BOOST_AUTO_TEST_CASE(bad_scenarios) {
    expect_refused("syntax", "name: x\nframes: [unclosed\n", 0, "YAML syntax error");
    expect_refused("top_key", one_frame() + "colour: red\n", 4, "colour");
    expect_refused("param_key", one_frame() + "parameters:\n  fast.treshold: 10\n", 5, "fast.treshold");
    expect_refused("type", one_frame() + "parameters:\n  fast.threshold: abc\n", 5, "fast.threshold");
    expect_refused("range", one_frame() + "parameters:\n  fast.threshold: 300\n", 5, "fast.threshold");
    expect_refused("missing_file", "frames:\n  files:\n    - " + frame(0) + "\n    - /nonexistent/f.png\n", 4,
                   "/nonexistent/f.png");
    expect_refused("missing_folder", "frames:\n  folder: no_such_folder\n", 2, "no_such_folder");
    expect_refused("set_bogus", one_frame(), 0, "bogus", " --set bogus=1");
}

BOOST_AUTO_TEST_CASE(failed_run_leaves_previous_output) {
    const fs::path good = write_scenario("good.yaml", one_frame());
    const fs::path out = tmp().dir / "kept";
    const Result ok = run("run " + good.string() + " -o " + out.string());
    BOOST_REQUIRE_MESSAGE(ok.code == 0, ok.output);
    const std::string report = slurp(out / "report.json"), csv = slurp(out / "features" / "frame_0000.csv");
    BOOST_REQUIRE(!report.empty());
    const fs::path bad = write_scenario("bad.yaml", one_frame() + "parameters:\n  fast.threshold: abc\n");
    const Result r = run("run " + bad.string() + " -o " + out.string());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(slurp(out / "report.json") == report);
    BOOST_TEST(slurp(out / "features" / "frame_0000.csv") == csv);
    const Result s = run("run " + good.string() + " -o " + out.string() + " --set bogus=1");
    BOOST_TEST(s.code == 2);
    BOOST_TEST(slurp(out / "report.json") == report);
}

// The approximately-timed style (the base protocol's phases, arbitration in simulated time)
// computes the same features and, with nothing contending, the same frame latency within 2 %.
BOOST_AUTO_TEST_CASE(approximately_timed_same_bits_same_latency_without_contention) {
    const std::string two = "frames:\n  files:\n    - " + frame(0) + "\n    - " + frame(1) + "\n";
    const fs::path sc = write_scenario("two.yaml", two);
    const fs::path lt = tmp().dir / "lt", at = tmp().dir / "at";
    const Result a = run("run " + sc.string() + " -o " + lt.string());
    const Result b = run("run " + sc.string() + " -o " + at.string() + " --set timing.style=at");
    BOOST_REQUIRE_MESSAGE(a.code == 0, a.output);
    BOOST_REQUIRE_MESSAGE(b.code == 0, b.output);
    for (const char* f : {"frame_0000.csv", "frame_0001.csv"})
        BOOST_TEST(slurp(lt / "features" / f) == slurp(at / "features" / f), f);
    const auto rl = nlohmann::json::parse(slurp(lt / "report.json")), ra = nlohmann::json::parse(slurp(at / "report."
                                                                                                            "json"));
    BOOST_TEST(ra["parameters"]["timing.style"].get<std::string>() == "at");
    const double l = rl["summary"]["latency_ms"].get<double>(), t = ra["summary"]["latency_ms"].get<double>();
    BOOST_TEST(t == l, boost::test_tools::tolerance(0.02));
}

// The memory system's parameters that contradict each other or cannot be: refused before the
// simulation, naming the file, line and key.
BOOST_AUTO_TEST_CASE(bad_memory_system_parameters) {
    const std::string p = one_frame() + "parameters:\n";
    expect_refused("bus_clock_0", p + "  bus.clock_hz: 0\n", 5, "bus.clock_hz");
    expect_refused("outstanding_0", p + "  dma.outstanding: 0\n", 5, "dma.outstanding");
    expect_refused("outstanding_over", p + "  bus.max_outstanding: 2\n  dma.outstanding: 4\n", 6,
                   "more than bus.max_outstanding");
    expect_refused("row_size", p + "  ddr.row_bytes: 3000\n", 5, "ddr.row_bytes' = '3000': expected a power of two");
    expect_refused("banks", p + "  ddr.banks: 6\n", 5, "ddr.banks");
    expect_refused("burst_beats", p + "  dma.burst_bytes: 100\n", 5, "multiple of bus.width_bytes");
    expect_refused("traffic_outstanding", p + "  traffic.outstanding: 9\n", 5, "traffic.outstanding");
}

// With a background master on the bus, the approximately-timed DMA waits for the channels:
// the frame takes longer, the report shows the stall and each initiator's share, and the
// features do not change. Every link's protocol checker stays silent meanwhile.
BOOST_AUTO_TEST_CASE(contention_shows_in_approximately_timed_and_checkers_stay_silent) {
    const fs::path sc = write_scenario("contend.yaml", one_frame());
    const fs::path quiet = tmp().dir / "quiet", busy = tmp().dir / "busy", lt_checked = tmp().dir / "lt_checked";
    const std::string at = " --set timing.style=at --set debug.protocol_check=on";
    const std::string load = " --set traffic.bytes_per_s=2.4e9 --set traffic.burst_bytes=1024 --set camera.fps=200";
    const Result q = run("run " + sc.string() + " -o " + quiet.string() + at);
    const Result b = run("run " + sc.string() + " -o " + busy.string() + at + load);
    const Result l = run("run " + sc.string() + " -o " + lt_checked.string() + " --set debug.protocol_check=on" + load);
    BOOST_REQUIRE_MESSAGE(q.code == 0, q.output);
    BOOST_REQUIRE_MESSAGE(b.code == 0, b.output);
    BOOST_REQUIRE_MESSAGE(l.code == 0, l.output);
    for (const fs::path& d : {busy, lt_checked})
        BOOST_TEST(slurp(d / "features" / "frame_0000.csv") == slurp(quiet / "features" / "frame_0000.csv"));
    const auto rq = nlohmann::json::parse(slurp(quiet / "report.json")), rb = nlohmann::json::parse(slurp(busy / "repor"
                                                                                                                 "t."
                                                                                                                 "jso"
                                                                                                                 "n"));
    const double lq = rq["summary"]["latency_ms"].get<double>(), lb = rb["summary"]["latency_ms"].get<double>();
    BOOST_TEST_MESSAGE("latency without / with background traffic: " << lq << " / " << lb << " ms");
    BOOST_TEST(lb > 1.02 * lq);
    const auto& dma_q = rq["bus"][2];
    const auto& dma_b = rb["bus"][2];
    BOOST_TEST(dma_b["initiator"].get<std::string>() == "orb.dma");
    BOOST_TEST(dma_b["stall_ns"].get<double>() > 2 * dma_q["stall_ns"].get<double>());
    const auto& tr = rb["bus"][3];
    BOOST_TEST(tr["initiator"].get<std::string>() == "traffic");
    BOOST_TEST(tr["byte_share"].get<double>() > 0.1);
    double shares = 0;
    for (const auto& i : rb["bus"]) shares += i["bus_share"].get<double>();
    BOOST_TEST(shares == 1.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(rq["bus"][3]["transactions"].get<std::uint64_t>() == 0u);
    BOOST_TEST(rb["memory"]["traffic_bursts"].get<std::uint64_t>() > 0u);
}
