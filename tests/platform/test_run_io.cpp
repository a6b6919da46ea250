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

#include "tests/cli_support.hpp"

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
    return orbvp::test::run_program("/usr/bin/env", "PATH='" + path + "' '" + std::string(ORBVP_BIN) + "' " + args, tmp());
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
    const std::set<std::string> expected = {".orbvp-output", "report.json", "trace.csv", "trace.json", "trace.vcd", "power.csv",
                                            "power.png", "timeline.png", "features/frame_0000.csv", "features/frame_0001.csv",
                                            "features/frame_0002.csv", "features/frame_0003.csv", "features/frame_0004.csv",
                                            "features/frame_0005.csv", "features/frame_0006.csv", "features/frame_0007.csv"};
    BOOST_TEST(names == expected, "no script, log or plot data is left behind");
    BOOST_REQUIRE(fb.size() == fa.size());
    for (const auto& [name, text] : fa) {
        if (name == "report.json" || name == ".orbvp-output") continue;  // host wall times; the folder's own name
        BOOST_TEST((fb.at(name) == text), name << " differs between two equal runs");
    }
    // report.json differs only in the host's timings.
    auto without_wall_times = [](std::string text) {
        auto j = nlohmann::json::parse(text);
        for (const char* k : {"simulation_wall_s", "simulation_ms_per_frame", "frame_decode_ms_per_frame", "frame_wait_ms_per_frame"})
            j["summary"].erase(k);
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
