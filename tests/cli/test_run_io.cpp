// `orbvp run`'s input and output paths: every output file byte-identical between two runs (and
// nothing left over: no gnuplot script, log or data), and a gnuplot that fails or is missing
// reported as such, with nothing written.
#define BOOST_TEST_MODULE test_run_io
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("run_io");
    return t;
}

// `orbvp run` with the environment's PATH replaced by `path` when it is given.
orbvp::test::CliRun run(const std::string& args, const std::string& path = "") {
    if (path.empty()) return orbvp::test::run_program(ORBVP_BIN, args, tmp());
    return orbvp::test::run_program("/usr/bin/env", "PATH='" + path + "' '" + std::string(ORBVP_BIN) + "' " + args,
                                    tmp());
}

// Every regular file below `dir`, by its path relative to it.
std::map<std::string, std::string> files_of(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
    return files;
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_runs_write_byte_identical_files_and_nothing_else) {
    const fs::path a = tmp().dir / "a", b = tmp().dir / "b";
    for (const fs::path& out : {a, b}) {
        const auto r = run("run scenarios/default.yaml -o " + out.string());
        BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    }
    const auto fa = files_of(a), fb = files_of(b);
    std::set<std::string> names;
    for (const auto& [name, text] : fa) names.insert(name);
    const std::set<std::string> expected = {".orbvp-output",
                                            "report.json",
                                            "trace.csv",
                                            "trace.json",
                                            "trace.vcd",
                                            "power.csv",
                                            "power.png",
                                            "timeline.png",
                                            "features/frame_0000.csv",
                                            "features/frame_0001.csv",
                                            "features/frame_0002.csv",
                                            "features/frame_0003.csv",
                                            "features/frame_0004.csv",
                                            "features/frame_0005.csv",
                                            "features/frame_0006.csv",
                                            "features/frame_0007.csv"};
    BOOST_TEST(names == expected, "no script, log or plot data is left behind");
    BOOST_REQUIRE(fb.size() == fa.size());
    for (const auto& [name, text] : fa) {
        if (name == "report.json" || name == ".orbvp-output") continue;  // host wall times; the folder's own name
        BOOST_TEST((fb.at(name) == text), name << " differs between two equal runs");
    }
    // report.json differs only in the host's timings.
    auto without_wall_times = [](std::string text) {
        auto j = nlohmann::json::parse(text);
        for (const char* k : orbvp::test::host_timing_keys()) j["summary"].erase(k);
        return j.dump();
    };
    BOOST_TEST(without_wall_times(fa.at("report.json")) == without_wall_times(fb.at("report.json")));
}

BOOST_AUTO_TEST_CASE(a_failing_or_missing_gnuplot_is_an_error_and_writes_nothing) {
    // A gnuplot that reads its commands and fails, as a broken installation would.
    const fs::path bin = tmp().dir / "bin";
    fs::create_directories(bin);
    {
        std::ofstream s(bin / "gnuplot");
        s << "#!/bin/sh\ncat > /dev/null\necho 'gnuplot: cannot open the terminal' >&2\nexit 1\n";
    }
    fs::permissions(bin / "gnuplot", fs::perms::owner_all);
    const fs::path out = tmp().dir / "broken";
    const auto r = run("run scenarios/default.yaml -o " + out.string(), bin.string() + ":/usr/bin:/bin");
    BOOST_TEST(r.code == 1, r.output());
    BOOST_TEST(r.err.find("gnuplot failed") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("cannot open the terminal") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(out));
    // No gnuplot at all.
    const fs::path empty = tmp().dir / "empty_bin";
    fs::create_directories(empty);
    const auto m = run("run scenarios/default.yaml -o " + out.string(), empty.string());
    BOOST_TEST(m.code == 1, m.output());
    BOOST_TEST(m.err.find("gnuplot") != std::string::npos, m.err);
    BOOST_TEST(!fs::exists(out));
}

// Frames decoded ahead on their own thread, cycled (frames.repeat): every frame's features are
// those `orbvp extract` finds in its file, byte for byte.
BOOST_AUTO_TEST_CASE(decoded_ahead_frames_give_the_features_of_orbvp_extract) {
    const std::vector<std::string> files = {orbvp::test::bundled_frame(0), orbvp::test::bundled_frame(5),
                                            orbvp::test::bundled_frame(11)};
    const fs::path scenario = tmp().dir / "cycled.yaml";
    {
        std::ofstream s(scenario);
        s << "name: cycled\nframes:\n  files: [" << files[0] << ", " << files[1] << ", " << files[2]
          << "]\n  repeat: 7\n";
    }
    const fs::path out = tmp().dir / "cycled";
    const auto r = run("run " + scenario.string() + " -o " + out.string());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string csv = tmp() / ("extract" + std::to_string(i) + ".csv");
        const auto e = run("extract " + files[i] + " -o " + csv);
        BOOST_REQUIRE_MESSAGE(e.code == 0, e.output());
        for (std::size_t f = i; f < 7; f += files.size()) {
            char name[32];
            std::snprintf(name, sizeof name, "features/frame_%04zu.csv", f);
            BOOST_TEST((slurp(out / name) == slurp(csv)), name << " differs from orbvp extract " << files[i]);
        }
    }
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    const auto& s = report["summary"];
    BOOST_TEST(s["frame_decode_ms_per_frame"].get<double>() > 0.0);
    BOOST_TEST(s["frame_decode_wait_ms_per_frame"].get<double>() >= 0.0);
    BOOST_TEST(s["frame_decode_wait_ms_per_frame"].get<double>() <= s["simulation_ms_per_frame"].get<double>());
    BOOST_TEST(s["output_write_ms_per_frame"].get<double>() > 0.0);  // its feature CSVs, written as frames came
}

// A frame file that is damaged inside (its pixels are decoded only when the camera needs them)
// or missing is refused when the frames are checked: exit 2, its name, before the simulation.
BOOST_AUTO_TEST_CASE(a_damaged_or_missing_frame_is_refused_before_the_simulation) {
    std::string png = slurp(orbvp::test::bundled_frame(2));
    const std::string good = slurp(orbvp::test::bundled_frame(0));
    for (std::size_t i = png.size() / 2; i < png.size() / 2 + 64; ++i) png[i] = char(png[i] ^ 0x5A);
    const std::string damaged = tmp() / "damaged.png";
    std::ofstream(damaged, std::ios::binary) << png;
    const std::string first = tmp() / "first.png";
    std::ofstream(first, std::ios::binary) << good;
    const std::string missing = tmp() / "missing.png";
    for (const auto& [frame, said] : {std::pair{damaged, damaged + ": corrupt PNG (the CRC of its IDAT chunk"},
                                      std::pair{missing, "frames.files: '" + missing + "': no such file"}}) {
        const fs::path scenario = tmp().dir / "bad_frames.yaml";
        std::ofstream(scenario) << "name: bad\nframes:\n  files: [" << first << ", " << first << ", " << frame << "]\n";
        const fs::path out = tmp().dir / "bad";
        const auto r = run("run " + scenario.string() + " -o " + out.string() + " -v");
        BOOST_TEST(r.code == 2, r.output());
        BOOST_TEST(r.err.find(said) != std::string::npos, r.err);
        BOOST_TEST(r.output().find("simulat") == std::string::npos, "refused before the simulation: " << r.output());
        BOOST_TEST(!fs::exists(out));
    }
}

// --outputs report: report.json equal to a full run's (host timings aside) and trace.csv, no
// other file, no gnuplot (none on PATH here); --outputs traces,plots: those files, byte for
// byte a full run's. A word it does not know: exit 2, nothing written.
BOOST_AUTO_TEST_CASE(outputs_write_what_is_asked_and_the_same_report) {
    const fs::path full = tmp().dir / "outputs_full", report = tmp().dir / "outputs_report",
                   some = tmp().dir / "outputs_some";
    const fs::path no_gnuplot = tmp().dir / "no_gnuplot_bin";
    fs::create_directories(no_gnuplot);
    for (const auto& [out, args, path] : {std::tuple{full, std::string(), std::string()},
                                          std::tuple{report, std::string(" --outputs report"), no_gnuplot.string()},
                                          std::tuple{some, std::string(" --outputs traces,plots"), std::string()}}) {
        const auto r = run("run scenarios/default.yaml -q -o " + out.string() + args, path);
        BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    }
    std::set<std::string> names;
    for (const auto& [name, text] : files_of(report)) names.insert(name);
    BOOST_TEST((names == std::set<std::string>{".orbvp-output", "report.json", "trace.csv"}));
    auto without_wall_times = [](std::string text) {
        auto j = nlohmann::json::parse(text);
        for (const char* k : orbvp::test::host_timing_keys()) j["summary"].erase(k);
        return j.dump();
    };
    BOOST_TEST(without_wall_times(slurp(report / "report.json")) == without_wall_times(slurp(full / "report.json")));
    BOOST_TEST((slurp(report / "trace.csv") == slurp(full / "trace.csv")));
    const auto fs_some = files_of(some);
    for (const char* f : {"trace.json", "trace.vcd", "power.csv", "power.png", "timeline.png", "trace.csv"})
        BOOST_TEST((fs_some.count(f) && fs_some.at(f) == slurp(full / f)), f);
    BOOST_TEST(!fs::exists(some / "features"));
    const fs::path bad = tmp().dir / "outputs_bad";
    const auto r = run("run scenarios/default.yaml -o " + bad.string() + " --outputs report,trace");
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find("--outputs: 'trace' is no output") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(bad));
}

// --frame-cache: a second run reads every frame from the cache the first one filled, and its
// outputs are the first run's.
BOOST_AUTO_TEST_CASE(a_frame_cache_is_filled_once_and_changes_no_output) {
    const fs::path cache = tmp().dir / "frame_cache";
    const fs::path a = tmp().dir / "cached_a", b = tmp().dir / "cached_b";
    for (const fs::path& out : {a, b}) {
        const auto r = run("run scenarios/default.yaml -q -o " + out.string() + " --frame-cache " + cache.string());
        BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    }
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(cache)) entries += e.path().extension() == ".gray";
    BOOST_TEST(entries == 8u);  // the default scenario's eight frames, once each
    const auto fa = files_of(a), fb = files_of(b);
    for (const auto& [name, text] : fa)
        if (name != "report.json" && name != ".orbvp-output") BOOST_TEST((fb.at(name) == text), name);
}
