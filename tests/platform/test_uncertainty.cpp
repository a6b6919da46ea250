// orbvp uncertainty's pieces without running the platform: the Latin hypercube's strata and
// reproducibility, percentiles and the regression ranking against a figure linear in two
// assumptions (closed form), the plausible ranges of the parameter table and of scenario files
// (with their errors), the technology file's ranges, and the plan of points a study runs.
#define BOOST_TEST_MODULE test_uncertainty
#include "tlm/testing/sc_test_main.hpp"

#include <cmath>
#include <functional>
#include <fstream>
#include <set>

#include "platform/config/scenario.hpp"
#include "platform/soc/soc_config.hpp"
#include "platform/uncertainty/latin_hypercube.hpp"
#include "platform/uncertainty/sensitivity.hpp"
#include "platform/uncertainty/uncertainty_plan.hpp"
#include "platform/uncertainty/uncertainty_report.hpp"
#include "tests/cli/cli_support.hpp"
#include "tlm/config/param_table.hpp"
#include "tlm/technology.hpp"

using namespace orbvp;

namespace {

const test::ScratchDir& tmp() {
    static const test::ScratchDir t("uncertainty_unit");
    return t;
}

std::string one_frame(const std::string& file, const std::string& parameters) {
    return test::tum_scenario(tmp(), file, "one", 1, "parameters:\n" + parameters);
}

}  // namespace

BOOST_AUTO_TEST_CASE(latin_hypercube_holds_one_sample_per_stratum) {
    const std::size_t n = 50, dims = 4;
    const std::vector<std::string> names{"a", "b", "c", "d"};
    const auto lhs = latin_hypercube(n, names, 7);
    BOOST_TEST_REQUIRE(lhs.size() == n);
    for (std::size_t d = 0; d < dims; ++d) {
        std::set<std::size_t> strata;
        for (const auto& p : lhs) {
            BOOST_TEST((p[d] >= 0.0 && p[d] < 1.0));
            strata.insert(std::size_t(p[d] * double(n)));
        }
        BOOST_TEST(strata.size() == n);  // every stratum exactly once
    }
    BOOST_TEST((latin_hypercube(n, names, 7) == lhs));  // to the bit
    BOOST_TEST((latin_hypercube(n, names, 8) != lhs));
    BOOST_TEST((lhs[0][0] != lhs[0][1]));  // each name a stream of its own
    // a name's column is the same whatever else is sampled: two studies pair their shared ones
    const auto other = latin_hypercube(n, {"x", "c"}, 7);
    for (std::size_t i = 0; i < n; ++i) BOOST_TEST(other[i][1] == lhs[i][2]);
}

BOOST_AUTO_TEST_CASE(quantiles_interpolate_between_order_statistics) {
    BOOST_TEST(quantile({3, 1, 2, 4, 5}, 0.5) == 3.0);
    BOOST_TEST(quantile({1, 2}, 0.25) == 1.25);
    BOOST_TEST(quantile({1, 2, 3}, 1.0) == 3.0);
    BOOST_TEST(quantile({7}, 0.05) == 7.0);
}

// y = 3 a + b with a uniform on [0, 1] and b on [0, 2]: y's variance is 9/12 + 4/12, so a
// explains 9/13 of it and b 4/13 (SRC^2), and y, a trapezoid on [0, 5], has its 5 % point where
// y^2 / 12 = 0.05 (sqrt 0.6) and its 95 % point symmetric to it. A tail's quantile from n samples
// is off by about 1.6 % of sqrt 0.6 at n = 20000 (one standard error); the tolerances are 3 of them.
BOOST_AUTO_TEST_CASE(linear_figure_matches_the_closed_form) {
    const std::size_t n = 20000;
    const auto u = latin_hypercube(n, {"a", "b", "c"}, 1);
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    for (const auto& p : u) {
        x.push_back({p[0], 2 * p[1], p[2]});  // the third assumption does not matter
        y.push_back(3 * p[0] + 2 * p[1]);
    }
    const Regression r = standardized_regression(x, y);
    BOOST_TEST(r.y_varies);
    BOOST_TEST(r.r2 == 1.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.src[0] * r.src[0] == 9.0 / 13, boost::test_tools::tolerance(0.01));
    BOOST_TEST(r.src[1] * r.src[1] == 4.0 / 13, boost::test_tools::tolerance(0.01));
    BOOST_TEST(std::abs(r.src[2]) < 1e-9);
    BOOST_TEST(quantile(y, 0.05) == std::sqrt(0.6), boost::test_tools::tolerance(0.05));
    BOOST_TEST(quantile(y, 0.95) == 5 - std::sqrt(0.6), boost::test_tools::tolerance(0.01));
    BOOST_TEST(quantile(y, 0.5) == 2.5, boost::test_tools::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(a_figure_nothing_moves_has_no_ranking) {
    const Regression r = standardized_regression({{1, 2}, {2, 1}, {3, 3}}, {5, 5, 5});
    BOOST_TEST(!r.y_varies);
    BOOST_TEST(r.src[0] == 0.0);
}

// Every parameter whose value the table calls an assumption (or the paper silent on) has a
// plausible range with its reason, within its limits and around its default.
BOOST_AUTO_TEST_CASE(every_assumption_has_a_range) {
    ParamSet p;
    SocConfig::declare(p);
    int ranged = 0;
    for (const auto& s : p.specs()) {
        const bool numeric = s.kind == ParamSet::Kind::Int || s.kind == ParamSet::Kind::Real;
        const bool assumed =
            s.doc.find("assumption") != std::string::npos || s.doc.find("paper silent") != std::string::npos;
        if (numeric && assumed) BOOST_TEST(s.ranged, s.key << " is an assumption without a range");
        if (!s.ranged) continue;
        ++ranged;
        BOOST_TEST(!s.range_why.empty(), s.key);
        BOOST_TEST((s.min <= s.low && s.low <= std::stod(s.value) && std::stod(s.value) <= s.high && s.high <= s.max),
                   s.key);
    }
    BOOST_TEST(ranged >= 10);
}

BOOST_AUTO_TEST_CASE(a_table_range_outside_its_limits_is_a_programming_error) {
    struct T {
        int v = 0;
    };
    BOOST_CHECK_THROW(ParamTable<T>().integer("t.v", &T::v, 5, 0, 10, "", "doc").range(6, 8, "why"), std::logic_error);
    BOOST_CHECK_THROW(ParamTable<T>().integer("t.v", &T::v, 5, 0, 10, "", "doc").range(1, 11, "why"), std::logic_error);
    ParamSet p;
    ParamTable<T>().integer("t.v", &T::v, 5, 0, 10, "", "doc").range(1, 9, "why").declare(p);
    BOOST_TEST(p.spec("t.v").ranged);
    BOOST_TEST(p.spec("t.v").low == 1.0);
    BOOST_TEST(p.to_markdown().find("| 1 .. 9: why |") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_scenario_narrows_or_widens_a_range) {
    const std::string f = one_frame("ranged.yaml",
                                    "  ddr.controller_ns: {value: 25, range: {low: 5, high: 80}}\n"
                                    "  l2.acp_latency_ns: {range: {low: 40, high: 50}}\n");
    const Scenario sc = load_scenario(f, {}, &SocConfig::declare);
    const auto& ddr = sc.params.spec("ddr.controller_ns");
    BOOST_TEST(ddr.value == "25");
    BOOST_TEST((ddr.low == 5 && ddr.high == 80));
    BOOST_TEST(ddr.range_origin == f + ":6");
    const auto& l2 = sc.params.spec("l2.acp_latency_ns");
    BOOST_TEST(l2.value == "60");  // the range alone leaves the value
    BOOST_TEST((l2.low == 40 && l2.high == 50));
    // the report records values only: the same parameters as a scenario without ranges
    const Scenario plain = load_scenario(one_frame("plain.yaml", "  ddr.controller_ns: 25\n"), {}, &SocConfig::declare);
    BOOST_TEST(sc.params.to_json() == plain.params.to_json());
}

BOOST_AUTO_TEST_CASE(bad_ranges_name_the_file_line_and_key) {
    const auto err = [](const std::string& file, const std::string& param) -> std::string {
        try {
            load_scenario(one_frame(file, param), {}, &SocConfig::declare);
        } catch (const ParamError& e) {
            return e.what();
        }
        return "";
    };
    const std::string inverted = err("inv.yaml", "  ddr.controller_ns: {range: {low: 50, high: 10}}\n");
    BOOST_TEST(inverted.find("inv.yaml:6: parameter 'ddr.controller_ns' range = {50, 10}: expected low <= high") !=
                   std::string::npos,
               inverted);
    const std::string beyond = err("beyond.yaml", "  ddr.controller_ns: {range: {low: 0, high: 5000}}\n");
    BOOST_TEST(beyond.find("beyond.yaml:6: parameter 'ddr.controller_ns' range = {0, 5000}: expected low <= high, both "
                           "in [0, 1000]") != std::string::npos,
               beyond);
    const std::string text = err("text.yaml", "  ddr.controller_ns: {range: {low: ten, high: 20}}\n");
    BOOST_TEST(text.find("text.yaml:6: parameter 'ddr.controller_ns' range.low: expected low: NUMBER and high: "
                         "NUMBER") != std::string::npos,
               text);
    const std::string half = err("half.yaml", "  ddr.controller_ns: {range: {low: 10}}\n");
    BOOST_TEST(half.find("half.yaml:6: parameter 'ddr.controller_ns' range: expected {low: L, high: H}") !=
                   std::string::npos,
               half);
    const std::string field = err("field.yaml", "  ddr.controller_ns: {value: 20, spread: 3}\n");
    BOOST_TEST(field.find("field.yaml:6: parameter 'ddr.controller_ns.spread': expected a single value or {value: V, "
                          "range: {low: L, high: H}}") != std::string::npos,
               field);
    const std::string choice = err("choice.yaml", "  input.path: {range: {low: 1, high: 2}}\n");
    BOOST_TEST(choice.find("choice.yaml:6: parameter 'input.path' range = {1, 2}: expected no range") !=
                   std::string::npos,
               choice);
    const std::string fraction = err("frac.yaml", "  dma.outstanding: {range: {low: 1.5, high: 4}}\n");
    BOOST_TEST(fraction.find("expected integer ends") != std::string::npos, fraction);
}

BOOST_AUTO_TEST_CASE(the_plan_samples_every_ranged_parameter_reproducibly) {
    const std::string f = one_frame("plan.yaml", "  bus.clock_hz: {range: {low: 150e6, high: 150e6}}\n");
    const UncertaintyPlan a = plan_uncertainty(f, 8, 3, tmp() / "study"),
                          b = plan_uncertainty(f, 8, 3, tmp() / "study");
    BOOST_TEST_REQUIRE(a.samples.size() == 8u);
    BOOST_TEST_REQUIRE(!a.sampled.empty());
    for (const auto& s : a.sampled) BOOST_TEST(s.key != "bus.clock_hz");  // zero width: fixed
    bool fixed = false;
    for (const auto& s : a.fixed) fixed = fixed || s.key == "bus.clock_hz";
    BOOST_TEST(fixed);
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        BOOST_TEST(a.samples[i].hash == b.samples[i].hash);
        for (std::size_t j = 0; j < a.sampled.size(); ++j)
            BOOST_TEST((a.values[i][j] >= a.sampled[j].low && a.values[i][j] <= a.sampled[j].high), a.sampled[j].key);
    }
    BOOST_TEST(a.at_low.size() == a.sampled.size());
    // the technology file's ranged coefficients are sampled through variants of the file, each
    // named by its contents, with the sampled value on the coefficient's line
    bool static_w = false;
    for (const auto& s : a.sampled) static_w = static_w || (s.technology && s.key == "device.static_w");
    BOOST_TEST(static_w);
    BOOST_TEST(a.technology_files.size() >= 8u);
    BOOST_TEST((a.technology_files == b.technology_files));
    for (const auto& [file, text] : a.technology_files)
        BOOST_TEST(text.find("static_w: {value: ") != std::string::npos);
    BOOST_TEST(a.distinct_points().size() <= 1 + 8 + 2 * a.sampled.size());
}

// The technology file: every assumed coefficient of the bundled one gives its plausible range,
// around its value; a range that is not {low, high} around the value is refused naming the key.
BOOST_AUTO_TEST_CASE(every_technology_assumption_has_a_range) {
    const Technology t = Technology::load("scenarios/tech/stratix_v.yaml");
    int assumed = 0;
    for (const auto& [key, c] : t.coefficients()) {
        if (!c.assumption) continue;
        ++assumed;
        BOOST_TEST(c.ranged, key << " is an assumption without a range");
        BOOST_TEST((c.low <= c.values.at(0) && c.values.at(0) <= c.high), key);
    }
    BOOST_TEST(assumed >= 20);
    const auto refused = [](const std::string& range) -> std::string {
        const std::string f = test::technology_variant(tmp(), "tech.yaml", R"(range: \{low: 1, high: 2\})", range);
        try {
            Technology::load(f);
        } catch (const TechnologyFileError& e) {
            return e.what();
        }
        return "";
    };
    BOOST_TEST(refused("range: {low: 2, high: 1}").find("device.static_w.range") != std::string::npos);
    BOOST_TEST(refused("range: {low: 1.6, high: 2}").find("expected low <= value <= high") != std::string::npos);
    BOOST_TEST(refused("range: [1, 2]").find("expected {low: L, high: H}") != std::string::npos);
}

// y = (a - 1/2)^2 + b / 10 with a, b uniform on [0, 1]: symmetric in a, so a's slope and SRC are
// near 0 and the linear fit explains only b's part; the first-order indices are the closed form
// Var((a - 1/2)^2) = 1/180 and Var(b / 10) = 1/1200 over their sum (1200/1380 and 180/1380), and
// an assumption that does not matter reads near 0.
BOOST_AUTO_TEST_CASE(first_order_indices_hold_where_the_response_is_not_linear) {
    const std::size_t n = 4096;
    const auto u = latin_hypercube(n, {"a", "b", "c"}, 3);
    std::vector<double> y;
    for (const auto& p : u) y.push_back((p[0] - 0.5) * (p[0] - 0.5) + p[1] / 10);
    const Regression r = standardized_regression(u, y);
    BOOST_TEST(r.r2 < 0.2);  // SRC^2 would credit b with everything it explains
    const std::vector<double> s = first_order_indices(u, y);
    BOOST_TEST(s[0] == 1200.0 / 1380, boost::test_tools::tolerance(0.03));
    BOOST_TEST(s[1] == 180.0 / 1380, boost::test_tools::tolerance(0.1));
    BOOST_TEST(s[2] < 0.01);
    BOOST_TEST((first_order_indices(u, std::vector<double>(n, 4.0)) == std::vector<double>(3, 0.0)));
}

// --set fixes a ranged key (a measured or fitted value): it is in every point and not sampled.
BOOST_AUTO_TEST_CASE(a_set_value_is_fixed_not_sampled) {
    const std::string f = one_frame("fixed.yaml", "  ddr.controller_ns: 20\n");
    const UncertaintyPlan p = plan_uncertainty(f, 4, 1, tmp() / "fixed", {"ddr.controller_ns=33"});
    for (const auto& s : p.sampled) BOOST_TEST(s.key != "ddr.controller_ns");
    bool fixed = false;
    for (const auto& s : p.fixed) fixed = fixed || (s.key == "ddr.controller_ns" && s.nominal == "33");
    BOOST_TEST(fixed);
    for (const auto& s : p.samples[0].sets()) BOOST_TEST(s != "ddr.controller_ns=20");
    BOOST_TEST(p.nominal.fixed == std::vector<std::string>{"ddr.controller_ns=33"});
}

namespace {

// A report whose every figure is v.
nlohmann::json report_of(double v) {
    nlohmann::json r = {{"summary", nlohmann::json::object()}, {"resources", {{"total", nlohmann::json::object()}}}};
    for (const auto& f : uncertainty_figures()) r["summary"][f] = v;
    return r;
}

}  // namespace

// Two studies of the same seed and size pair their samples: a figure equal to a shared
// assumption in both is equal pair by pair (ratio 1 everywhere, never below), and one that
// adds 1 to it in the other is always above. Unpaired draws would give P near 1/2 and a spread.
BOOST_AUTO_TEST_CASE(two_studies_pair_on_their_shared_assumptions) {
    const std::string fa = one_frame("a.yaml", "  camera.fps: 30\n"), fb = one_frame("b.yaml", "  camera.fps: 25\n");
    const UncertaintyPlan a = plan_uncertainty(fa, 16, 4, tmp() / "a"), b = plan_uncertainty(fb, 16, 4, tmp() / "b");
    std::size_t k = 0;
    while (a.sampled.at(k).key != "ddr.controller_ns") ++k;
    ReportsByHash ra, rb, rb_plus;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        BOOST_TEST_REQUIRE(b.sampled.at(k).key == a.sampled[k].key);
        ra.emplace(a.samples[i].hash, report_of(a.values[i][k]));
        rb.emplace(b.samples[i].hash, report_of(b.values[i][k]));
        rb_plus.emplace(b.samples[i].hash, report_of(b.values[i][k] + 1));
    }
    const nlohmann::json same = comparison_json(a, ra, b, rb), above = comparison_json(a, ra, b, rb_plus);
    BOOST_TEST(same["pairs"] == 16);
    BOOST_TEST(same["figures"]["latency_ms"]["p_below"] == 0.0);
    BOOST_TEST(same["figures"]["latency_ms"]["ratio_p5"] == 1.0);
    BOOST_TEST(same["figures"]["latency_ms"]["ratio_p95"] == 1.0);
    BOOST_TEST(above["figures"]["energy_per_frame_mj"]["p_below"] == 1.0);
    bool shared = false;
    for (const auto& s : same["shared"])
        shared = shared || (s["key"] == "ddr.controller_ns" && s["same_range"] == true);
    BOOST_TEST(shared);
}
