// `orbvp sweep --uncertainty N` as a user runs it, on one real frame: a 2 x 1 grid whose swept key
// (fast.threshold) is itself an assumption with a range. Each point gets its study, its interval
// columns and error bars; the swept key is fixed at the point's value in every run of its study;
// the same seed gives the same files (from the command line or the spec's uncertainty:); the
// existing columns are those of the sweep without it; bad input is refused before anything runs.
#define BOOST_TEST_MODULE test_sweep_uncertainty_cli
#include "tlm/testing/sc_test_main.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::CommandSuite sweep(ORBVP_BIN, "sweep", "sweep_uncertainty_cli");
const orbvp::test::ScratchDir& tmp() { return sweep.scratch; }

// One frame, and the bundled technology file without its ranges (test_uncertainty_cli does the
// same), so that a point's study samples the parameters' 12 assumptions: 4 short runs a point.
std::string scenario() {
    static const std::string path = [] {
        const std::string tech = tmp() / "unranged.yaml";
        std::ofstream(tech) << std::regex_replace(slurp("scenarios/tech/stratix_v.yaml"),
                                                  std::regex(R"(range: \{[^}]*\}, )"), "");
        return orbvp::test::tum_scenario(tmp(), "one.yaml", "one", 1,
                                         "parameters:\n  power.technology: " + tech + "\n");
    }();
    return path;
}

std::string write_spec(const std::string& name, const std::string& extra = "") {
    scenario();
    const std::string p = tmp() / name;
    std::ofstream(p) << "scenario: one.yaml\ngrid:\n  fast.threshold: [10, 30]\n  clock.hz: [203e6]\n" << extra;
    return p;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(slurp(p));
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::stringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    BOOST_TEST_REQUIRE((it != header.end()), name);
    return std::size_t(it - header.begin());
}

// The text of every point's uncertainty.json, by its folder.
std::map<std::string, std::string> studies(const fs::path& out) {
    std::map<std::string, std::string> s;
    for (const auto& e : fs::directory_iterator(out / "uncertainty"))
        s[e.path().filename().string()] = slurp(e.path() / "uncertainty.json");
    return s;
}

const std::vector<std::string> kFigures{"latency_ms",  "throughput_fps", "sustained_fps",     "energy_per_frame_mj",
                                        "avg_power_w", "aluts",          "registers",         "bram_bytes",
                                        "dsps",        "skipped_frames", "features_per_frame"};

}  // namespace

BOOST_AUTO_TEST_CASE(intervals_at_each_point) {
    const fs::path out = tmp().dir / "studied";
    const auto r = sweep(write_spec("grid.yaml") + " -o " + out.string() + " -j 2 --uncertainty 4");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    BOOST_TEST(r.out.find("sweep: uncertainty of 2 points, 4 samples each: 0 runs failed") != std::string::npos, r.out);
    const auto rows = read_csv(out / "results.csv");
    BOOST_TEST_REQUIRE(rows.size() == 3u);
    const auto& h = rows[0];
    // the sweep's own columns first, in their places, then three per figure
    BOOST_TEST_REQUIRE(h.size() == 2 + kFigures.size() + 3 + 3 * kFigures.size());
    BOOST_TEST(h[2 + kFigures.size() + 2] == "run_dir");
    for (std::size_t i = 0; i < kFigures.size(); ++i) {
        BOOST_TEST(h[2 + i] == kFigures[i]);
        BOOST_TEST(h[5 + kFigures.size() + 3 * i] == kFigures[i] + "_p5");
        BOOST_TEST(h[6 + kFigures.size() + 3 * i] == kFigures[i] + "_p50");
        BOOST_TEST(h[7 + kFigures.size() + 3 * i] == kFigures[i] + "_p95");
    }
    const auto results = nlohmann::json::parse(slurp(out / "results.json"));
    BOOST_TEST(results.at("uncertainty") == (nlohmann::json{{"samples", 4}, {"seed", 1}}));
    std::map<std::string, double> latency_p50;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto& row = rows[i];
        BOOST_TEST_REQUIRE(row.size() == h.size());
        const std::string threshold = row[column(h, "fast.threshold")];
        const auto& point = results.at("points").at(i - 1);
        BOOST_TEST(point.at("parameters").at("fast.threshold") == threshold);
        const std::string dir = point.at("uncertainty_dir").get<std::string>();
        BOOST_TEST(dir == "uncertainty/" + point.at("hash").get<std::string>());
        const auto study = nlohmann::json::parse(slurp(out / dir / "uncertainty.json"));
        BOOST_TEST(study.at("samples") == 4);
        BOOST_TEST(study.at("samples_failed") == 0);
        // the swept key is fixed at the point's value, not sampled
        for (const auto& a : study.at("assumptions")) BOOST_TEST(a.at("key") != "fast.threshold");
        bool fixed = false;
        for (const auto& a : study.at("fixed"))
            fixed = fixed || (a.at("key") == "fast.threshold" && a.at("value") == threshold);
        BOOST_TEST(fixed, threshold);
        BOOST_TEST(study.at("assumptions").size() == 12u);  // the 13 ranged parameters less fast.threshold
        for (const auto& f : kFigures) {
            const double p5 = std::stod(row[column(h, f + "_p5")]), p50 = std::stod(row[column(h, f + "_p50")]),
                         p95 = std::stod(row[column(h, f + "_p95")]), nominal = std::stod(row[column(h, f)]);
            BOOST_TEST((p5 <= p50 && p50 <= p95), f);
            const auto& fig = study.at("figures").at(f);
            // the study's nominal run is the point's (results.csv has 10 digits)
            BOOST_TEST_INFO(f);
            BOOST_TEST(fig.at("nominal").get<double>() == nominal, boost::test_tools::tolerance(1e-9));
            BOOST_TEST(point.at("intervals").at(f).at("p50").get<double>() == fig.at("p50").get<double>(), f);
            if (fig.at("zero_width").get<bool>()) BOOST_TEST((p5 == nominal && p95 == nominal), f);
        }
        BOOST_TEST(std::stod(row[column(h, "dsps_p5")]) == std::stod(row[column(h, "dsps_p95")]));  // nothing moves it
        // the assumptions move the latency on either side of the point's value
        BOOST_TEST(std::stod(row[column(h, "latency_ms_p95")]) > std::stod(row[column(h, "latency_ms_p5")]));
        latency_p50[threshold] = std::stod(row[column(h, "latency_ms_p50")]);
    }
    // the same draws at both points: their intervals differ by the swept value alone, and a lower
    // threshold finds more corners, each described
    BOOST_TEST(latency_p50.at("10") > latency_p50.at("30"));
    // every run of both studies (2 points + 2 x 4 samples) has the point's threshold, no other
    std::size_t runs = 0;
    for (const auto& e : fs::directory_iterator(out / "runs")) {
        if (!e.is_directory()) continue;
        ++runs;
        const auto rep = nlohmann::json::parse(slurp(e.path() / "report.json"));
        const int t = rep.at("parameters").at("fast.threshold").get<int>();
        BOOST_TEST((t == 10 || t == 30), e.path().string() << ": fast.threshold " << t);
    }
    BOOST_TEST(runs == 10u);
    // the Pareto plot draws each point's intervals
    BOOST_TEST(fs::is_regular_file(out / "pareto.png"));
    BOOST_TEST(slurp(out / "plots" / "pareto.gp").find("using 1:2:3:4:5:6 with xyerrorbars") != std::string::npos);
    BOOST_TEST(slurp(out / "plots" / "fast.threshold.gp").find("with yerrorlines") != std::string::npos);
    BOOST_TEST(slurp(out / ".orbvp-output").find("\"uncertainty\"") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(same_seed_same_files_and_without_it_the_sweep_as_before) {
    const fs::path cli = tmp().dir / "seeded", key = tmp().dir / "keyed", plain = tmp().dir / "plain",
                   other = tmp().dir / "other_seed";
    const auto a =
        sweep(write_spec("seeded.yaml") + " -o " + cli.string() + " -j 2 --uncertainty 3 --uncertainty-seed 7");
    BOOST_TEST_REQUIRE(a.code == 0, a.output());
    // the spec's key, from scratch in another folder: the same results.csv and studies, to the byte
    const auto b =
        sweep(write_spec("keyed.yaml", "uncertainty: {samples: 3, seed: 7}\n") + " -o " + key.string() + " -j 2");
    BOOST_TEST_REQUIRE(b.code == 0, b.output());
    BOOST_TEST(slurp(key / "results.csv") == slurp(cli / "results.csv"));
    BOOST_TEST(studies(key) == studies(cli));
    // again into the first folder: every run reused, the same files
    const auto again =
        sweep(write_spec("seeded.yaml") + " -o " + cli.string() + " -j 2 --uncertainty 3 --uncertainty-seed 7");
    BOOST_TEST_REQUIRE(again.code == 0, again.output());
    BOOST_TEST(again.err.find("6/6 runs/") != std::string::npos, again.err);
    BOOST_TEST(slurp(cli / "results.csv") == slurp(key / "results.csv"));
    BOOST_TEST(studies(cli) == studies(key));
    // another seed: other intervals, the same points
    const auto c = sweep(write_spec("seeded.yaml") + " -o " + other.string() + " -j 2 --uncertainty 3");
    BOOST_TEST_REQUIRE(c.code == 0, c.output());
    const auto seeded = read_csv(cli / "results.csv"), reseeded = read_csv(other / "results.csv");
    BOOST_TEST(seeded[1][column(seeded[0], "latency_ms")] == reseeded[1][column(reseeded[0], "latency_ms")]);
    BOOST_TEST(seeded[1][column(seeded[0], "latency_ms_p95")] != reseeded[1][column(reseeded[0], "latency_ms_p95")]);
    // without --uncertainty: the sweep's columns alone, each as the studied sweep gave it, and none
    // of the studies' files
    const auto p = sweep(write_spec("seeded.yaml") + " -o " + plain.string() + " -j 2");
    BOOST_TEST_REQUIRE(p.code == 0, p.output());
    const auto plain_rows = read_csv(plain / "results.csv");
    BOOST_TEST_REQUIRE(plain_rows.size() == seeded.size());
    for (std::size_t i = 0; i < seeded.size(); ++i) {
        BOOST_TEST_REQUIRE(plain_rows[i].size() == 2 + kFigures.size() + 3);
        for (std::size_t c = 0; c < plain_rows[i].size(); ++c) BOOST_TEST(plain_rows[i][c] == seeded[i][c]);
    }
    BOOST_TEST(!fs::exists(plain / "uncertainty"));
    BOOST_TEST(!fs::exists(plain / "tech"));
    BOOST_TEST(!nlohmann::json::parse(slurp(plain / "results.json")).contains("uncertainty"));
    BOOST_TEST(!nlohmann::json::parse(slurp(plain / "sweep.json")).contains("uncertainty"));
    BOOST_TEST(slurp(plain / "plots" / "pareto.gp").find("errorbars") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_before_anything_runs) {
    const fs::path never = tmp().dir / "never";
    const auto expect_refused = [&](const std::string& args, const std::string& message) {
        const auto r = sweep(args + " -o " + never.string());
        BOOST_TEST(r.code == 2, args << ": " << r.output());
        BOOST_TEST(r.err.find(message) != std::string::npos, args << ": " << r.err);
        BOOST_TEST(!fs::exists(never), args);
    };
    const std::string spec = write_spec("plain.yaml");
    expect_refused(spec + " --uncertainty 1", "--uncertainty");
    expect_refused(spec + " --uncertainty-seed 3", "--uncertainty-seed: needs --uncertainty N");
    expect_refused(write_spec("one_sample.yaml", "uncertainty: {samples: 1}\n"),
                   "one_sample.yaml:5: uncertainty.samples: expected an integer of at least 2, not 1");
    expect_refused(write_spec("half.yaml", "uncertainty: {samples: 2.5}\n"),
                   "uncertainty.samples: expected an "
                   "integer");
    expect_refused(write_spec("typo.yaml", "uncertainty: {samples: 4, sead: 1}\n"),
                   "typo.yaml:5: unknown key 'uncertainty.sead' (expected samples, seed)");
    expect_refused(write_spec("no_samples.yaml", "uncertainty: {seed: 1}\n"), "uncertainty: expected samples");
    const std::string find = tmp() / "find.yaml";
    std::ofstream(find) << "scenario: one.yaml\nfind: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, "
                           "require: \"latency_ms <= 16.7\"}\n";
    expect_refused(find + " --uncertainty 4", "a find: spec bisects on each point's figures");
    std::ofstream(tmp() / "find_key.yaml") << slurp(find) << "uncertainty: {samples: 4}\n";
    expect_refused(tmp() / "find_key.yaml", "a find: spec bisects on each point's figures");
    const auto collect = sweep("--collect " + never.string() + " --uncertainty 4");
    BOOST_TEST(collect.code == 2, collect.output());
    BOOST_TEST(collect.err.find("--uncertainty: given to the sweep that was submitted, not to --collect") !=
                   std::string::npos,
               collect.err);
    BOOST_TEST(!fs::exists(never));
}
