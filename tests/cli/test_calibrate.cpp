// orbvp calibrate: the bounded least squares on known models (recovery, integers, ill-posed
// problems reported as such), bad specs refused with file:line:key and nothing written, and the
// --params parameter files it writes for orbvp run.
#define BOOST_TEST_MODULE test_calibrate
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "platform/calibrate/calibration_fit.hpp"
#include "platform/calibrate/calibration_spec.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace orbvp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("calibrate");
    return t;
}

orbvp::test::CliRun orbvp_cli(const std::string& args) { return orbvp::test::run_program(ORBVP_BIN, args, tmp()); }

// y = a x + b at x = 1..k (or (a + b) x: only the sum matters), residuals relative to the measured y.
BatchEvaluator line_model(std::vector<double> xs, double a, double b, bool sum_only = false) {
    return [=](const std::vector<Eigen::VectorXd>& batch) {
        std::vector<Eigen::VectorXd> out;
        for (const auto& p : batch) {
            Eigen::VectorXd r(xs.size());
            for (std::size_t i = 0; i < xs.size(); ++i) {
                const double want = a * xs[i] + b, got = sum_only ? (p[0] + p[1]) * xs[i] : p[0] * xs[i] + p[1];
                r[Eigen::Index(i)] = (got - want) / want;
            }
            out.push_back(r);
        }
        return out;
    };
}

}  // namespace

BOOST_AUTO_TEST_CASE(recovers_known_parameters_within_their_bounds) {
    const FitOutcome f = fit_bounded({{"a", 0.1, 10, 5}, {"b", -5, 50, 0}}, 3, line_model({1, 2, 3}, 2.5, 7), 1e3);
    BOOST_TEST(f.identifiable);
    BOOST_TEST(f.parameters[0] == 2.5, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(f.parameters[1] == 7.0, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(f.condition_number < 1e3);
    // A true value outside the bounds ends on the bound.
    const FitOutcome edge = fit_bounded({{"a", 0.1, 2, 1}, {"b", -5, 50, 0}}, 3, line_model({1, 2, 3}, 2.5, 7), 1e3);
    BOOST_TEST(edge.parameters[0] <= 2.0);
    BOOST_TEST(edge.parameters[0] == 2.0, boost::test_tools::tolerance(1e-3));
    // Integer parameters come back as integers.
    const FitOutcome in = fit_bounded({{"a", 0, 10, 5, true}, {"b", -5, 50, 0}}, 3, line_model({1, 2, 3}, 3, 7), 1e3);
    BOOST_TEST(in.parameters[0] == 3.0);
}

BOOST_AUTO_TEST_CASE(ill_posed_problems_are_reported_not_fitted) {
    // Fewer figures than parameters.
    const FitOutcome few = fit_bounded({{"a", 0.1, 10, 5}, {"b", -5, 50, 0}}, 1, line_model({1}, 2.5, 7), 1e3);
    BOOST_TEST(!few.identifiable);
    BOOST_TEST(few.why.find("1 measured figures for 2 parameters") != std::string::npos);
    BOOST_TEST(!std::isfinite(few.condition_number));
    // Two parameters that move every figure the same way: only a + b is determined.
    const FitOutcome sum =
        fit_bounded({{"a", 0.1, 10, 5}, {"b", 0.1, 10, 1}}, 3, line_model({1, 2, 3}, 4, 0, true), 1e3);
    BOOST_TEST(!sum.identifiable);
    BOOST_REQUIRE(sum.directions.size() == 1u);
    BOOST_TEST(sum.directions[0].parameters.size() == 2u);  // a and b together
    BOOST_TEST(sum.parameters[0] + sum.parameters[1] == 4.0, boost::test_tools::tolerance(1e-6));
}

// `key: range` takes the scenario's plausible range as the bounds: the one orbvp uncertainty
// samples (the table's 7 .. 30 for fast.threshold, a scenario's own where it gives one).
BOOST_AUTO_TEST_CASE(a_plausible_range_bounds_the_fit) {
    const std::string sc = fs::absolute("tests/cli/data/calibration/one_frame.yaml").string();
    const std::string spec = tmp() / "ranged.yaml";
    std::ofstream(spec) << "scenario: " << sc
                        << "\nfit:\n  fast.threshold: range\nmeasurements:\n  - name: a\n    latency_ms: 10\n";
    const orbvp::CalibrationSpec s = orbvp::load_calibration_spec(spec);
    BOOST_TEST_REQUIRE(s.fit.size() == 1u);
    BOOST_TEST(s.fit[0].min == 7.0);
    BOOST_TEST(s.fit[0].max == 30.0);
    BOOST_TEST(s.fit[0].integer);
}

BOOST_AUTO_TEST_CASE(bad_specs_are_refused_with_file_line_and_key) {
    const std::string sc = fs::absolute("tests/cli/data/calibration/one_frame.yaml").string();
    const std::string good_fit = "fit:\n  pipeline.pixels_per_clock: {min: 0.1, max: 2}\n";
    const std::string good_meas = "measurements:\n  - name: a\n    latency_ms: 10\n";
    struct Case {
        std::string name, text, needle;
        int line;
    };
    const std::vector<Case> cases = {
        {"unknown_key", "scenario: " + sc + "\n" + good_fit + good_meas + "tolerance: 3\n", "tolerance", 7},
        {"reversed", "scenario: " + sc + "\nfit:\n  pipeline.pixels_per_clock: {min: 2, max: 0.1}\n" + good_meas,
         "bounds reversed", 3},
        {"outside_range", "scenario: " + sc + "\nfit:\n  pipeline.pixels_per_clock: {min: 0.001, max: 2}\n" + good_meas,
         "outside the parameter's range", 3},
        {"unknown_param", "scenario: " + sc + "\nfit:\n  pipeline.pixel_per_clock: {min: 0.1, max: 2}\n" + good_meas,
         "unknown parameter", 3},
        {"choice_param", "scenario: " + sc + "\nfit:\n  timing.style: {min: 0, max: 1}\n" + good_meas, "only numeric",
         3},
        {"bad_start",
         "scenario: " + sc + "\nfit:\n  pipeline.pixels_per_clock: {min: 0.1, max: 2, start: 3}\n" + good_meas, "start",
         3},
        {"no_such_figure", "scenario: " + sc + "\n" + good_fit + "measurements:\n  - name: a\n    latency_mss: 10\n",
         "no report has this figure", 6},
        {"fixed_fitted",
         "scenario: " + sc + "\n" + good_fit +
             "measurements:\n  - name: a\n    set: {pipeline.pixels_per_clock: 1}\n    latency_ms: 1\n",
         "is being fitted", 6},
        {"bad_set",
         "scenario: " + sc + "\n" + good_fit +
             "measurements:\n  - name: a\n    set: {fast.threshold: 300}\n    latency_ms: 1\n",
         "fast.threshold", 6},
        {"not_a_number", "scenario: " + sc + "\n" + good_fit + "measurements:\n  - name: a\n    latency_ms: fast\n",
         "expected a number", 6},
        {"no_scenario_file", "scenario: nowhere.yaml\n" + good_fit + good_meas, "nowhere.yaml", 0},
        {"no_measurements", "scenario: " + sc + "\n" + good_fit, "no 'measurements'", 0},
        {"unranged", "scenario: " + sc + "\nfit:\n  pipeline.pixels_per_clock: range\n" + good_meas,
         "no plausible range", 3},
    };
    for (const Case& c : cases) {
        BOOST_TEST_CONTEXT(c.name) {
            const std::string spec = tmp() / (c.name + ".yaml"), out = tmp() / ("out_" + c.name);
            std::ofstream(spec) << c.text;
            const auto r = orbvp_cli("calibrate " + spec + " -o " + out);
            BOOST_TEST(r.code == 2);
            BOOST_TEST_INFO(r.output());
            BOOST_TEST(r.output().find(c.needle) != std::string::npos);
            if (c.line) BOOST_TEST(r.output().find(c.name + ".yaml:" + std::to_string(c.line)) != std::string::npos);
            BOOST_TEST(!fs::exists(out));
        }
    }
}

BOOST_AUTO_TEST_CASE(parameter_files_apply_after_the_scenario_and_before_set) {
    const std::string sc = "tests/cli/data/calibration/one_frame.yaml";
    const std::string a = tmp() / "a.yaml", b = tmp() / "b.yaml", out = tmp() / "params_out";
    std::ofstream(a) << "parameters:\n  fast.threshold: 30\n  pipeline.pixels_per_clock: 0.5\n";
    std::ofstream(b) << "parameters:\n  fast.threshold: 35\n";
    const auto r = orbvp_cli("run " + sc + " -o " + out + " --params " + a + " --params " + b +
                             " --set pipeline.pixels_per_clock=0.75");
    BOOST_REQUIRE(r.code == 0);
    const nlohmann::json rep = nlohmann::json::parse(orbvp::test::slurp(out + "/report.json"));
    BOOST_TEST(rep["parameters"]["fast.threshold"].get<double>() == 35);  // the later file wins
    BOOST_TEST(rep["parameter_origins"]["fast.threshold"].get<std::string>().find("b.yaml:2") != std::string::npos);
    BOOST_TEST(rep["parameters"]["pipeline.pixels_per_clock"].get<double>() == 0.75);  // --set wins
    std::ofstream(b) << "parameters:\n  fast.treshold: 35\n";
    const auto bad = orbvp_cli("run " + sc + " -o " + tmp() / "params_bad" + " --params " + b);
    BOOST_TEST(bad.code == 2);
    BOOST_TEST(bad.output().find("b.yaml:2") != std::string::npos);
    BOOST_TEST(!fs::exists(tmp() / "params_bad"));
}

BOOST_AUTO_TEST_CASE(shipped_specs_load) {
    for (const char* s :
         {"scenarios/calibration/fang2017.yaml", "scenarios/calibration/fang2017_krait.yaml",
          "scenarios/calibration/fang2017_i5.yaml", "scenarios/calibration/fang2017_krait_measured.yaml",
          "scenarios/calibration/fang2017_i5_measured.yaml", "tests/cli/data/calibration/recover.yaml"}) {
        BOOST_TEST_CONTEXT(s) {
            const CalibrationSpec spec = load_calibration_spec(s);
            BOOST_TEST(!spec.fit.empty());
            BOOST_TEST(!spec.measurements.empty());
        }
    }
    // Every summary figure a spec may name is in a real report's summary.
    const std::string out = tmp() / "figures";
    BOOST_REQUIRE(orbvp_cli("run tests/cli/data/calibration/one_frame.yaml -o " + out).code == 0);
    const nlohmann::json rep = nlohmann::json::parse(orbvp::test::slurp(out + "/report.json"));
    for (const std::string& k : summary_figures()) {
        BOOST_TEST_INFO(k);
        BOOST_TEST(rep["summary"][k].is_number());
    }
}
