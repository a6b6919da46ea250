// Energy and power of `orbvp run` from the parts: they move the right way with the clock (a real
// trade-off between full rate and camera rate), the threshold and the descriptor's parallelism;
// a clock above the device's maximum and a bad technology file are refused before simulating.
#define BOOST_TEST_MODULE test_energy_cli
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("energy_cli");
    return t;
}

std::string scenario() {
    static const std::string p = orbvp::test::tum_scenario(tmp(), "two.yaml", "two", 2);
    return p;
}

nlohmann::json summary(const std::string& sets) {
    static int n = 0;
    const std::string out = tmp() / ("out" + std::to_string(n++));
    const orbvp::test::CliRun r =
        orbvp::test::run_program(ORBVP_BIN, "run " + scenario() + " -o " + out + " " + sets, tmp());
    BOOST_TEST_INFO(r.output());
    BOOST_REQUIRE(r.code == 0);
    return nlohmann::json::parse(orbvp::test::slurp(out + "/report.json"));
}

double get(const nlohmann::json& rep, const char* key) { return rep["summary"][key].get<double>(); }

}  // namespace

BOOST_AUTO_TEST_CASE(clock_sweep_is_a_trade_off) {
    const nlohmann::json slow = summary("--set clock.hz=100e6"), fast = summary("--set clock.hz=400e6");
    BOOST_TEST(get(fast, "latency_ms") < get(slow, "latency_ms"));
    // At full rate the static power is paid over a shorter frame: faster is cheaper per frame...
    BOOST_TEST(get(fast, "energy_per_frame_mj") < get(slow, "energy_per_frame_mj"));
    // ...at camera rate the frame period is fixed and the clock tree runs all of it: slower is cheaper.
    BOOST_TEST(get(fast, "energy_per_frame_camera_rate_mj") > get(slow, "energy_per_frame_camera_rate_mj"));
    BOOST_TEST(get(fast, "clocked_power_w") == 4 * get(slow, "clocked_power_w"), boost::test_tools::tolerance(1e-9));
    // The events' energy does not depend on the clock.
    BOOST_TEST(fast["summary"]["energy_breakdown_mj"]["full_rate"]["events"].get<double>() ==
                   slow["summary"]["energy_breakdown_mj"]["full_rate"]["events"].get<double>(),
               boost::test_tools::tolerance(1e-9));
    // Gating the clock while idle removes the clock tree from the idle time.
    const nlohmann::json gated = summary("--set clock.hz=400e6 --set power.clock_gating=idle");
    BOOST_TEST(get(gated, "energy_per_frame_camera_rate_mj") < get(fast, "energy_per_frame_camera_rate_mj"));
    // Idle time and the ARM's work are in the camera-rate figure.
    const auto& cam = fast["summary"]["energy_breakdown_mj"]["camera_rate"];
    BOOST_TEST(cam["cpu"].get<double>() > 0.0);
    BOOST_TEST(cam["device_static"].get<double>() == 1e3 * get(fast, "static_power_w") / 30.0,
               boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(energy_follows_the_work) {
    const nlohmann::json base = summary("");
    const nlohmann::json low = summary("--set fast.threshold=10");  // more corners, more features
    BOOST_TEST(get(low, "features_per_frame") > get(base, "features_per_frame"));
    BOOST_TEST(get(low, "dynamic_energy_per_frame_mj") > get(base, "dynamic_energy_per_frame_mj"));
    const nlohmann::json p1 = summary("--set descriptor.tests_per_cycle=1");
    BOOST_TEST(get(p1, "latency_ms") > get(base, "latency_ms"));
    BOOST_TEST(p1["resources"]["total"]["aluts"].get<double>() < base["resources"]["total"]["aluts"].get<double>());
    BOOST_TEST(get(p1, "clocked_power_w") < get(base, "clocked_power_w"));
    const nlohmann::json n21 = summary("--set orientation.word_length=21");
    BOOST_TEST(n21["resources"]["blocks"]["orientation"]["aluts"].get<double>() >
               base["resources"]["blocks"]["orientation"]["aluts"].get<double>());
    const nlohmann::json disc = summary("--set descriptor.pattern_region=disc");  // the 31-line RB3
    BOOST_TEST(disc["resources"]["total"]["registers"].get<double>() <
               base["resources"]["total"]["registers"].get<double>());
    BOOST_TEST(get(disc, "clocked_power_w") < get(base, "clocked_power_w"));
    // Resolution: the same frames at 1280x720 (line buffers sized for it) cost more a frame.
    const std::string hd = orbvp::test::tum_scenario(tmp(), "hd.yaml", "hd", 2,
                                                     "  resize: 1280x720\nparameters:\n  frame.max_width: 1280\n  "
                                                     "frame.max_height: 720\n");
    const orbvp::test::CliRun r = orbvp::test::run_program(ORBVP_BIN, "run " + hd + " -o " + (tmp() / "out_hd"), tmp());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    const nlohmann::json big = nlohmann::json::parse(orbvp::test::slurp(tmp() / "out_hd/report.json"));
    BOOST_TEST(get(big, "latency_ms") > 2 * get(base, "latency_ms"));
    BOOST_TEST(get(big, "dynamic_energy_per_frame_mj") > 2 * get(base, "dynamic_energy_per_frame_mj"));
    BOOST_TEST(big["resources"]["total"]["bram_bytes"].get<double>() >
               base["resources"]["total"]["bram_bytes"].get<double>());
    // Every technology coefficient the run used is in its report, with its provenance.
    BOOST_TEST(base["technology"]["coefficients"]["device.static_w"].contains("assumption"));
}

BOOST_AUTO_TEST_CASE(clock_above_the_device_maximum_is_refused_before_simulating) {
    const std::string out = tmp() / "too_fast";
    const auto r =
        orbvp::test::run_program(ORBVP_BIN, "run " + scenario() + " -o " + out + " --set clock.hz=1e9", tmp());
    BOOST_TEST(r.code == 2);
    BOOST_TEST_INFO(r.output());
    BOOST_TEST(r.output().find("device.max_clock_hz") != std::string::npos);
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(bad_technology_file_is_refused_with_file_line_key) {
    std::ifstream in("scenarios/tech/stratix_v.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::string needle = "  static_w: {value: 1.5, range: {low: 1, high: 2}, assumption:";
    const std::size_t at = text.find(needle);
    BOOST_REQUIRE(at != std::string::npos);
    const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
    text.replace(at, needle.size(), "  static_w: {value: -1.5, range: {low: 1, high: 2}, assumption:");
    const std::string tech = tmp() / "bad_tech.yaml", out = tmp() / "bad_tech_out";
    std::ofstream(tech) << text;
    const auto r = orbvp::test::run_program(
        ORBVP_BIN, "run " + scenario() + " -o " + out + " --set power.technology=" + tech, tmp());
    BOOST_TEST(r.code == 2);
    BOOST_TEST_INFO(r.output());
    BOOST_TEST(r.output().find("bad_tech.yaml:" + std::to_string(line)) != std::string::npos);
    BOOST_TEST(r.output().find("device.static_w") != std::string::npos);
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(power_over_time_adds_up_to_the_run_energy) {
    const std::string out = tmp() / "trace";
    const auto r =
        orbvp::test::run_program(ORBVP_BIN, "run " + scenario() + " -o " + out + " --set power.window_us=50", tmp());
    BOOST_REQUIRE(r.code == 0);
    BOOST_TEST(fs::file_size(out + "/power.png") > 1000u);
    const nlohmann::json rep = nlohmann::json::parse(orbvp::test::slurp(out + "/report.json"));
    std::istringstream csv(orbvp::test::slurp(out + "/power.csv"));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> header;
    for (std::size_t a = 0, b; a != std::string::npos; a = b == std::string::npos ? b : b + 1)
        header.push_back(line.substr(a, (b = line.find(',', a)) - a));
    BOOST_TEST(header.front() == "time_ms");
    BOOST_TEST(header.back() == "total_w");
    for (const char* c : {"descriptor_w", "feature_detection_w", "ram1_w", "ddr_w", "static_w", "arm_w"})
        BOOST_TEST((std::find(header.begin(), header.end(), c) != header.end()));
    const std::size_t ddr = std::size_t(std::find(header.begin(), header.end(), "ddr_w") - header.begin());
    const double window_s = 50e-6;
    double blocks_j = 0, static_j = 0, peak = 0, t_prev = -1;
    int rows = 0;
    while (std::getline(csv, line)) {
        std::vector<double> v;
        for (std::size_t a = 0, b; a != std::string::npos; a = b == std::string::npos ? b : b + 1)
            v.push_back(std::stod(line.substr(a, (b = line.find(',', a)) - a)));
        BOOST_REQUIRE(v.size() == header.size());
        BOOST_TEST(v[0] > t_prev);
        t_prev = v[0];
        for (std::size_t c = 1; c < ddr; ++c) blocks_j += v[c] * window_s;
        static_j += v[ddr + 1] * window_s;
        peak = std::max(peak, v.back());
        ++rows;
    }
    BOOST_TEST(rows > 700);  // two frames at 30 FPS (about 38 ms) in 50 us windows
    const double end_s = static_j / rep["summary"]["static_power_w"].get<double>();
    BOOST_TEST(end_s == rows * window_s, boost::test_tools::tolerance(window_s / (rows * window_s)));
    // The blocks' columns hold their events and their clock trees over the run, nothing else.
    double events_j = 0;
    for (const auto& [name, m] : rep["modules"].items())
        if (name != "ddr")
            events_j += m["energy_per_frame_mj"].get<double>() * 1e-3 * rep["summary"]["frames"].get<double>();
    BOOST_TEST(blocks_j == events_j + rep["summary"]["clocked_power_w"].get<double>() * end_s,
               boost::test_tools::tolerance(1e-3));
    BOOST_TEST(rep["summary"]["peak_power_w"].get<double>() == peak, boost::test_tools::tolerance(1e-4));
    BOOST_TEST(peak >
               rep["summary"]["static_power_w"].get<double>() + rep["summary"]["ddr_background_power_w"].get<double>());
}

BOOST_AUTO_TEST_CASE(orb_in_software_on_the_arm) {
    const std::string hw = tmp() / "hw", sw1 = tmp() / "sw1", sw2 = tmp() / "sw2";
    BOOST_REQUIRE(orbvp::test::run_program(ORBVP_BIN, "run " + scenario() + " -o " + hw, tmp()).code == 0);
    BOOST_REQUIRE(
        orbvp::test::run_program(ORBVP_BIN, "run " + scenario() + " -o " + sw1 + " --set extractor.engine=arm", tmp())
            .code == 0);
    BOOST_REQUIRE(
        orbvp::test::run_program(
            ORBVP_BIN, "run " + scenario() + " -o " + sw2 + " --set extractor.engine=arm --set cpu.ipc=2", tmp())
            .code == 0);
    // The same features, bit for bit: the reference model is the accelerator's golden model.
    for (const char* f : {"/features/frame_0000.csv", "/features/frame_0001.csv"})
        BOOST_TEST(orbvp::test::slurp(hw + f) == orbvp::test::slurp(sw1 + f));
    const auto r1 = nlohmann::json::parse(orbvp::test::slurp(sw1 + "/report.json"));
    const auto r2 = nlohmann::json::parse(orbvp::test::slurp(sw2 + "/report.json"));
    // The extraction's cycles halve with twice the IPC (the frame read-back from DDR does not).
    BOOST_TEST(get(r2, "latency_ms") < 0.55 * get(r1, "latency_ms"));
    BOOST_TEST(get(r2, "latency_ms") > 0.45 * get(r1, "latency_ms"));
    // No FPGA in a software baseline: its energy is the core's.
    const auto& e = r1["summary"]["energy_breakdown_mj"]["full_rate"];
    BOOST_TEST(e["device_static"].get<double>() == 0.0);
    BOOST_TEST(e["clocked"].get<double>() == 0.0);
    BOOST_TEST(e["cpu"].get<double>() == e["total"].get<double>());
    // The core is busy longer than the latency (it tracks after extracting): no idle time at full rate.
    BOOST_TEST(get(r1, "cpu_active_ms") > get(r1, "latency_ms"));
    BOOST_TEST(get(r1, "energy_per_frame_mj") == get(r1, "cpu_active_power_w") * get(r1, "cpu_active_ms"),
               boost::test_tools::tolerance(1e-6));
}
