// orbvp calibrate on the platform itself: parameters recovered within 1 % from figures the
// platform produced, the calibrated.yaml reproducing them through orbvp run --params, and an
// ill-posed spec (one figure, two parameters) reported as such.
#define BOOST_TEST_MODULE test_calibrate_platform
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;

namespace {
const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("calibrate_platform");
    return t;
}
orbvp::test::CliRun orbvp_cli(const std::string& args) { return orbvp::test::run_program(ORBVP_BIN, args, tmp()); }
}  // namespace

BOOST_AUTO_TEST_CASE(recovers_parameters_from_the_platforms_own_figures) {
    const std::string out = tmp() / "recover";
    const auto r = orbvp_cli("calibrate tests/cli/data/calibration/recover.yaml -o " + out);
    BOOST_TEST_INFO(r.output());
    BOOST_REQUIRE(r.code == 0);
    const nlohmann::json c = nlohmann::json::parse(orbvp::test::slurp(out + "/calibration.json"));
    BOOST_TEST(c["identifiable"].get<bool>());
    BOOST_TEST(c["fitted"]["pipeline.pixels_per_clock"].get<double>() == 0.4, boost::test_tools::tolerance(0.01));
    BOOST_TEST(c["fitted"]["descriptor.latency_cycles"].get<double>() == 20.0, boost::test_tools::tolerance(0.01));
    BOOST_TEST(c["condition_number"].get<double>() < c["max_condition"].get<double>());
    BOOST_TEST(c["measurements"].size() == 2u);
    for (const auto& m : c["measurements"])
        for (const auto& f : m["figures"]) BOOST_TEST(std::abs(f["relative_residual"].get<double>()) < 1e-3);
    // The parameter file reproduces the measured latency.
    const auto run = orbvp_cli("run tests/cli/data/calibration/one_frame.yaml -o " + tmp() / "rerun" + " --params " +
                               out + "/calibrated.yaml --set fast.threshold=10");
    BOOST_REQUIRE(run.code == 0);
    const nlohmann::json rep = nlohmann::json::parse(orbvp::test::slurp(tmp() / "rerun/report.json"));
    BOOST_TEST(rep["summary"]["latency_ms"].get<double>() == 10.287218358, boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(one_figure_cannot_fix_two_parameters) {
    const std::string spec = tmp() / "ill.yaml", out = tmp() / "ill";
    std::ofstream(spec) << "scenario: " << fs::absolute("tests/cli/data/calibration/one_frame.yaml").string()
                        << "\nfit:\n  pipeline.pixels_per_clock: {min: 0.1, max: 2, start: 1}\n"
                           "  descriptor.latency_cycles: {min: 0, max: 100, start: 6}\n"
                           "measurements:\n  - name: t10\n    set: {fast.threshold: 10}\n    latency_ms: "
                           "10.287218358\n";
    const auto r = orbvp_cli("calibrate " + spec + " -o " + out);
    BOOST_TEST_INFO(r.output());
    BOOST_REQUIRE(r.code == 0);
    BOOST_TEST(r.output().find("NOT IDENTIFIABLE") != std::string::npos);
    const nlohmann::json c = nlohmann::json::parse(orbvp::test::slurp(out + "/calibration.json"));
    BOOST_TEST(!c["identifiable"].get<bool>());
    BOOST_TEST(c["condition_number"].is_null());
    BOOST_REQUIRE(!c["unidentifiable_directions"].empty());
    const auto& d = c["unidentifiable_directions"][0]["parameters"];
    BOOST_TEST((d.contains("pipeline.pixels_per_clock") || d.contains("descriptor.latency_cycles")));
    // The parameter file does not carry undetermined values as settings.
    const std::string yaml = orbvp::test::slurp(out + "/calibrated.yaml");
    BOOST_TEST(yaml.find("NOT identifiable") != std::string::npos);
    BOOST_TEST(yaml.find("# undetermined: ") != std::string::npos);
}
