// `orbvp run` of one scenario with different `--set`s, each made once per test process and kept:
// the command-line timing tests compare reports and features between alternatives. Needs the
// test's ORBVP_BIN (the program under test).
#pragma once
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <string>

#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace orbvp::test {

struct ReportRun {
    std::string dir;
    nlohmann::json report;
    double latency() const { return report["summary"]["latency_ms"].get<double>(); }
    const nlohmann::json& command(int frame, int k) const { return report["frames"][frame]["commands"][k]; }
    double registers() const { return report["resources"]["total"]["registers"].get<double>(); }
    double energy() const { return report["summary"]["energy_per_frame_mj"].get<double>(); }
    double energy(const char* block) const { return report["modules"][block]["energy_per_frame_mj"].get<double>(); }
};

// The run of `scenario` with `sets`, into scratch / "outN" at its first call.
inline const ReportRun& run_once(const ScratchDir& scratch, const std::string& scenario, const std::string& sets) {
    static std::map<std::string, ReportRun> runs;
    auto it = runs.find(scenario + "\n" + sets);
    if (it != runs.end()) return it->second;
    ReportRun r;
    r.dir = scratch / ("out" + std::to_string(runs.size()));
    const auto cli = run_program(ORBVP_BIN, "run " + scenario + " -o " + r.dir + " " + sets, scratch);
    BOOST_TEST_REQUIRE(cli.code == 0, cli.output());
    r.report = nlohmann::json::parse(slurp(r.dir + "/report.json"));
    return runs.emplace(scenario + "\n" + sets, std::move(r)).first->second;
}

// A suite's runs of two real VGA frames of the bundled TUM sequence, in a scratch folder of its
// own: with(sets) is run_once's report of the two frames with those `--set`s.
struct TwoFrameRuns {
    explicit TwoFrameRuns(const std::string& name)
        : scratch(name), scenario(tum_scenario(scratch, "two.yaml", "two", 2)) {}
    const ReportRun& with(const std::string& sets) const { return run_once(scratch, scenario, sets); }
    const ScratchDir scratch;
    const std::string scenario;
};

// Every line under `parameters:` of a scenario file carries a comment that `source` matches (a
// publication, a datasheet, a design, or "assumption"): how many such lines there are.
inline int argued_parameters(const std::string& file, const std::regex& source) {
    std::ifstream in(file);
    BOOST_TEST_REQUIRE(bool(in), file);
    bool in_parameters = false;
    int keys = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("parameters:", 0) == 0) in_parameters = true;
        if (!in_parameters || line.rfind("  ", 0) != 0) continue;
        ++keys;
        const auto hash = line.find('#');
        BOOST_TEST_REQUIRE(hash != std::string::npos, line << ": no comment");
        BOOST_TEST(std::regex_search(line.substr(hash), source), line);
    }
    return keys;
}

inline std::string features(const ReportRun& r, int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "/features/frame_%04d.csv", frame);
    return slurp(r.dir + name);
}

// `orbvp extract` of frame `index` (in name order) of the bundled TUM folder with `sets`: the
// reference model's feature CSV, which tum_scenario's frame `index` must reproduce.
inline std::string extract_features(const ScratchDir& scratch, int index, const std::string& sets) {
    namespace fs = std::filesystem;
    std::vector<fs::path> frames;
    for (const auto& e : fs::directory_iterator("scenarios/frames/tum_fr3_office"))
        if (e.path().extension() == ".png") frames.push_back(e.path());
    std::sort(frames.begin(), frames.end());
    const std::string out =
        scratch / ("model_" + std::to_string(index) + "_" + std::to_string(std::hash<std::string>()(sets)) + ".csv");
    const auto r = run_program(
        ORBVP_BIN, "extract " + fs::absolute(frames[std::size_t(index)]).string() + " -q -o " + out + " " + sets,
        scratch);
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    return slurp(out);
}

// Writes a one-frame scenario with `parameters` (YAML lines under parameters:, from line 5) and
// runs it: it must be refused before simulating (exit 2, nothing written), naming the file's
// line, the key and why.
inline void refused_before_simulating(const ScratchDir& scratch, const std::string& name, const std::string& parameters,
                                      int line, const std::string& key, const std::string& why) {
    namespace fs = std::filesystem;
    const std::string sc = scratch / (name + ".yaml");
    std::ofstream(sc) << "frames:\n  folder: " << fs::absolute("scenarios/frames/tum_fr3_office").string()
                      << "\n  count: 1\nparameters:\n"
                      << parameters;
    const std::string out = scratch / ("out_" + name);
    const auto r = run_program(ORBVP_BIN, "run " + sc + " -o " + out, scratch);
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find(sc + ":" + std::to_string(line)) != std::string::npos, r.err);
    BOOST_TEST(r.err.find(key) != std::string::npos, r.err);
    BOOST_TEST(r.err.find(why) != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(out));
}

inline double stall(const ReportRun& r, const std::string& block, const std::string& cause) {
    return r.report["modules"][block]["stall_cycles_by_cause"][cause].get<double>();
}

}  // namespace orbvp::test
