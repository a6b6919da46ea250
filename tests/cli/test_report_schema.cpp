// report.json against its schema (docs/report.schema.json, installed as
// share/orbvp/report.schema.json): every bundled scenario's report is valid, every key it has is
// described, its schema_version is the schema's and its orbvp_version is `orbvp --version`'s;
// every number the schema describes names its unit; and the checker refuses what the schema does
// not allow.
#define BOOST_TEST_MODULE test_report_schema
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/schema_subset.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("report_schema");
    return t;
}

json schema() { return json::parse(orbvp::test::slurp("docs/report.schema.json")); }

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (std::size_t i = 0; i < lines.size() && i < 20; ++i) s += "\n  " + lines[i];
    return s;
}

// The report of `orbvp run SCENARIO`, run once per scenario.
json report_of(const fs::path& scenario) {
    const std::string out = tmp() / ("out_" + scenario.stem().string());
    const orbvp::test::CliRun r =
        orbvp::test::run_program(ORBVP_BIN, "run " + scenario.string() + " -q -o '" + out + "'", tmp());
    BOOST_TEST_REQUIRE(r.code == 0, scenario << ": " << r.output());
    return json::parse(orbvp::test::slurp(out + "/report.json"));
}

bool is_number(const json& node) {
    const json t = node.value("type", json());
    const auto numeric = [](const json& one) { return one == "number" || one == "integer"; };
    return t.is_array() ? std::any_of(t.begin(), t.end(), numeric) : numeric(t);
}

// The numbers of the schema whose unit is neither in their key (latency_ms) nor in their
// description ("cycles over the run", "... (count)").
void unitless_numbers(const json& node, const std::string& path, const std::string& key,
                      std::vector<std::string>& found) {
    static const std::regex unit_suffix("_(ms|s|ns|us|mj|pj|w|hz|bytes|bits|cycles|fps)$");
    static const std::regex unit_first("^(ms|s|ns|us|W|mJ|pJ|Hz|MHz|bytes|bits|words|cycles|fraction)\\b");
    static const std::regex unit_named(
        "\\b(bytes|bits|words|cycles|frames per second)\\b|\\((count|index|code|register value)\\b|in the unit");
    if (!node.is_object()) return;
    const std::string d = node.value("description", "");
    if (is_number(node) && !std::regex_search(key, unit_suffix) && !std::regex_search(d, unit_first) &&
        !std::regex_search(d, unit_named))
        found.push_back(path + ": \"" + d + "\"");
    if (node.contains("properties"))
        for (const auto& [k, v] : node["properties"].items()) unitless_numbers(v, path + "/" + k, k, found);
    if (node.contains("items")) unitless_numbers(node["items"], path + "[]", key, found);
    if (node.contains("additionalProperties")) unitless_numbers(node["additionalProperties"], path + "/*", key, found);
    if (node.contains("$defs"))
        for (const auto& [k, v] : node["$defs"].items()) unitless_numbers(v, "#" + k, k, found);
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_number_names_its_unit) {
    std::vector<std::string> unitless;
    unitless_numbers(schema(), "", "", unitless);
    BOOST_TEST(unitless.empty(), "numbers without a unit in their key or description:" << joined(unitless));
    std::vector<std::string> planted;  // the check finds one
    json bad = schema();
    bad["properties"]["summary"]["properties"]["mystery"] = {{"type", "number"}, {"description", "how much"}};
    unitless_numbers(bad, "", "", planted);
    BOOST_TEST(planted.size() == 1u);
}

BOOST_AUTO_TEST_CASE(every_bundled_scenarios_report_is_valid_and_described) {
    orbvp::test::SchemaSubset checker(schema());
    const orbvp::test::CliRun version = orbvp::test::run_program(ORBVP_BIN, "--version", tmp());
    BOOST_TEST_REQUIRE(version.code == 0, version.output());
    BOOST_TEST_REQUIRE(version.out.rfind("orbvp ", 0) == 0, version.out);
    int scenarios = 0;
    for (const auto& e : fs::directory_iterator("scenarios")) {
        if (e.path().extension() != ".yaml") continue;
        ++scenarios;
        const json report = report_of(e.path());
        BOOST_TEST(checker.validate(report), e.path() << " is not valid:" << joined(checker.errors));
        BOOST_TEST(checker.undescribed.empty(),
                   e.path() << ": keys the schema does not describe:" << joined(checker.undescribed));
        BOOST_TEST(report["orbvp_version"].get<std::string>() + "\n" == version.out.substr(6));
    }
    BOOST_TEST(scenarios >= 5);
}

BOOST_AUTO_TEST_CASE(the_checker_refuses_what_the_schema_does_not_allow) {
    orbvp::test::SchemaSubset checker(schema());
    json report = report_of("scenarios/default.yaml");
    BOOST_TEST_REQUIRE(checker.validate(report), joined(checker.errors));
    const auto refused = [&](const json& bad, const std::string& message) {
        BOOST_TEST(!checker.validate(bad));
        BOOST_TEST(joined(checker.errors).find(message) != std::string::npos, joined(checker.errors));
    };
    json bad = report;
    bad["summary"]["latency_ms"] = "fast";
    refused(bad, "/summary/latency_ms: expected \"number\"");
    bad = report;
    bad.erase("summary");
    refused(bad, "/summary: missing");
    bad = report;
    bad["schema_version"] = 2;
    refused(bad, "/schema_version: expected 1");
    bad = report;
    bad["frames"][0]["status"] = "fine";
    refused(bad, "/frames/0/status: \"fine\" is not one of");
    bad = report;
    bad["modules"]["dma"]["busy_cycles"] = -1;
    refused(bad, "/modules/dma/busy_cycles: -1 is below the minimum");
    bad = report;
    bad["summary"]["new_figure"] = 1;
    refused(bad, "/summary/new_figure: not a key of the schema");
    BOOST_CHECK_THROW(orbvp::test::SchemaSubset(json{{"type", "object"}, {"pattern", "x"}}), std::invalid_argument);
}
