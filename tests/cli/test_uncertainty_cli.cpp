// `orbvp uncertainty` as a user runs it, on one real frame with a few samples: the files it
// writes, intervals that hold the samples' median, the paper's figures placed against them, the
// same file again from the same seed (its runs reused), and bad input refused before anything runs.
#define BOOST_TEST_MODULE test_uncertainty_cli
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("uncertainty_cli");
    return t;
}

orbvp::test::CliRun uncertainty(const std::string& args) {
    return orbvp::test::run_program(ORBVP_BIN, "uncertainty " + args, tmp());
}

}  // namespace

// The bundled technology file without its ranges (test_uncertainty checks that they are sampled),
// so that the study is the parameters' 12 assumptions: 1 + 6 + 24 short runs.
std::string unranged_technology() {
    const std::string p = tmp() / "unranged.yaml";
    std::ofstream(p) << std::regex_replace(slurp("scenarios/tech/stratix_v.yaml"), std::regex(R"(range: \{[^}]*\}, )"),
                                           "");
    return p;
}

BOOST_AUTO_TEST_CASE(study_of_one_frame) {
    const std::string sc = orbvp::test::tum_scenario(tmp(), "one.yaml", "one", 1,
                                                     "parameters:\n  ddr.controller_ns: {value: 20, range: {low: 10, "
                                                     "high: 200}}\n"
                                                     "  power.technology: " +
                                                         unranged_technology() + "\n");
    const std::string out = tmp() / "study";
    const auto r = uncertainty(sc + " -o " + out + " -n 6 -j 2 --seed 5");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    for (const char* f :
         {"uncertainty.json", "uncertainty.md", "tornado_latency_ms.png", "tornado_energy_per_frame_mj.png",
          "histogram_latency_ms.png", "histogram_energy_per_frame_mj.png"})
        BOOST_TEST(fs::is_regular_file(fs::path(out) / f), f);
    BOOST_TEST(slurp(fs::path(out) / ".orbvp-output").find("\"written_by\": \"orbvp uncertainty\"") !=
               std::string::npos);
    const std::string first = slurp(fs::path(out) / "uncertainty.json");
    const auto j = nlohmann::json::parse(first);
    BOOST_TEST(j["samples"] == 6);
    BOOST_TEST(j["samples_failed"] == 0);
    BOOST_TEST(j["seed"] == 5);
    for (const auto& [name, f] : j["figures"].items()) {
        BOOST_TEST_REQUIRE(f.contains("p5"), name);
        BOOST_TEST((f["p5"] <= f["p50"] && f["p50"] <= f["p95"]), name);
    }
    const auto& lat = j["figures"]["latency_ms"];
    BOOST_TEST(lat["p95"].get<double>() > lat["p5"].get<double>());  // the ranges move it
    BOOST_TEST(lat["paper"]["value"] == 14.8);
    BOOST_TEST(lat["paper"].contains("position"));
    BOOST_TEST(j["figures"]["dsps"]["zero_width"] == true);  // no assumption moves the DSPs
    bool ranged_from_file = false;
    for (const auto& a : j["assumptions"])
        ranged_from_file = ranged_from_file || (a["key"] == "ddr.controller_ns" && a["high"] == 200.0);
    BOOST_TEST(ranged_from_file);
    BOOST_TEST(slurp(fs::path(out) / "uncertainty.md").find("| latency_ms |") != std::string::npos);
    // again, the same seed: every run reused, the same file to the byte
    const auto again = uncertainty(sc + " -o " + out + " -n 6 -j 2 --seed 5");
    BOOST_TEST_REQUIRE(again.code == 0, again.output());
    BOOST_TEST(slurp(fs::path(out) / "uncertainty.json") == first);
    // and from scratch in another folder: every run again, the same file to the byte
    const std::string fresh = tmp() / "fresh";
    const auto scratch = uncertainty(sc + " -o " + fresh + " -n 6 -j 2 --seed 5");
    BOOST_TEST_REQUIRE(scratch.code == 0, scratch.output());
    BOOST_TEST(slurp(fs::path(fresh) / "uncertainty.json") == first);
    // a run of the same scenario beside the studies names the first, with its intervals; with
    // another --set it is another configuration, and with the scenario edited another scenario
    const auto run = orbvp::test::run_program(ORBVP_BIN, "run " + sc + " -o " + (tmp() / "run"), tmp());
    BOOST_TEST_REQUIRE(run.code == 0, run.output());
    BOOST_TEST(run.out.find("; uncertainty study of this scenario in " + fs::weakly_canonical(fresh).string() +
                            ", latency ") != std::string::npos,
               run.out);
    BOOST_TEST(run.out.find("and 1 more") != std::string::npos, run.out);
    const auto other = orbvp::test::run_program(
        ORBVP_BIN, "run " + sc + " -o " + (tmp() / "run2") + " --set fast.threshold=21", tmp());
    BOOST_TEST(other.out.find("uncertainty study") == std::string::npos, other.out);
    // 6 samples cannot fit 12 slopes: the ranking says it is the tornado's swing
    BOOST_TEST(lat["ranking"].get<std::string>().rfind("swing", 0) == 0);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_before_anything_runs) {
    const std::string sc = orbvp::test::tum_scenario(tmp(), "bad.yaml", "bad", 1,
                                                     "parameters:\n  ddr.controller_ns: {range: {low: 30, high: "
                                                     "10}}\n");
    const std::string out = tmp() / "never";
    const auto r = uncertainty(sc + " -o " + out + " -n 4");
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("bad.yaml:6: parameter 'ddr.controller_ns' range = {30, 10}: expected low <= high") !=
                   std::string::npos,
               r.err);
    BOOST_TEST(!fs::exists(out));
    const auto few = uncertainty(orbvp::test::tum_scenario(tmp(), "ok.yaml", "ok", 1) + " -o " + out + " -n 1");
    BOOST_TEST(few.code != 0);
    BOOST_TEST(!fs::exists(out));
}
