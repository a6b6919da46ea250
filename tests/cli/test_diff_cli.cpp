// `orbvp diff OUT_A OUT_B` on the buffering alternative, as an architect asks "what does
// descriptor.buffering=whole_image change?": the one parameter that differs with where each
// side set it, the latency, resources and per-block cycles side by side, the same rows in
// Markdown and JSON; and what is not a pair of runs is refused with exit 2, naming the file.
#define BOOST_TEST_MODULE test_diff_cli
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using orbvp::test::CliRun;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("diff_cli");
    return t;
}
CliRun orbvp_cli(const std::string& args) { return orbvp::test::run_program(ORBVP_BIN, args, tmp()); }

// One real VGA frame, run as the default design (A) and with the whole-image buffering (B).
const std::string& runs() {
    static const std::string both = [] {
        const std::string sc = orbvp::test::tum_scenario(tmp(), "one.yaml", "one", 1);
        for (const auto& [out, sets] :
             {std::pair<std::string, std::string>{"a", ""}, {"b", "--set descriptor.buffering=whole_image"}}) {
            const CliRun r = orbvp_cli("run " + sc + " -q -o " + tmp() / out + " " + sets);
            BOOST_TEST_REQUIRE(r.code == 0, r.output());
        }
        return tmp() / "a" + " " + tmp() / "b";
    }();
    return both;
}

const json* row(const json& rows, const std::string& key, const std::string& value) {
    for (const json& r : rows)
        if (r[key] == value) return &r;
    return nullptr;
}

}  // namespace

BOOST_AUTO_TEST_CASE(json_names_the_parameter_and_the_changed_figures) {
    const CliRun r = orbvp_cli("diff " + runs() + " --json");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    const json d = json::parse(r.out);
    BOOST_TEST_REQUIRE(d["parameters"].size() == 1u, d["parameters"].dump());
    const json& p = d["parameters"][0];
    BOOST_TEST(p["parameter"] == "descriptor.buffering");
    BOOST_TEST(p["a"] == "synchronized");
    BOOST_TEST(p["b"] == "whole_image");
    BOOST_TEST(p["a_origin"] == "default");
    BOOST_TEST(p["b_origin"] == "--set descriptor.buffering=whole_image");

    // Whole-image buffering waits for the image: slower, more block RAM.
    const json* latency = row(d["figures"], "figure", "summary.latency_ms");
    BOOST_TEST_REQUIRE(latency);
    BOOST_TEST((*latency)["b"].get<double>() > (*latency)["a"].get<double>());
    BOOST_TEST((*latency)["change"].get<double>() == (*latency)["b"].get<double>() - (*latency)["a"].get<double>(),
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST((*latency)["change_pct"].get<double>() ==
                   100.0 * (*latency)["change"].get<double>() / (*latency)["a"].get<double>(),
               boost::test_tools::tolerance(1e-9));
    const json* bram = row(d["figures"], "figure", "resources.total.bram_bytes");
    BOOST_TEST_REQUIRE(bram);
    BOOST_TEST((*bram)["change"].get<double>() > 0);
    // Each command's cycles as orbvp explain counts them: whole-image EXTRACTs wait for the level.
    const json* extract = row(d["figures"], "figure", "commands.EXTRACT 0.cycles_per_frame");
    BOOST_TEST_REQUIRE(extract);
    BOOST_TEST((*extract)["b"].get<double>() > (*extract)["a"].get<double>());
    BOOST_TEST(row(d["figures"], "figure", "commands.LOAD_FRAME.cycles_per_frame"));
    // The descriptor's stalls per frame: the report's total over its one frame.
    const json a = json::parse(orbvp::test::slurp(tmp() / "a/report.json"));
    const json* stalls = row(d["figures"], "figure", "modules.descriptor.stall_cycles_per_frame");
    BOOST_TEST_REQUIRE(stalls);
    BOOST_TEST((*stalls)["a"].get<double>() == a["modules"]["descriptor"]["stall_cycles"].get<double>());
    // A run diffed with itself changes nothing.
    const CliRun same = orbvp_cli("diff " + tmp() / "a" + " " + tmp() / "a" + " --json");
    BOOST_TEST_REQUIRE(same.code == 0, same.output());
    const json s = json::parse(same.out);
    BOOST_TEST(s["parameters"].empty());
    for (const json& f : s["figures"]) BOOST_TEST(f["change"].get<double>() == 0.0, f.dump());
}

BOOST_AUTO_TEST_CASE(markdown_has_the_same_rows) {
    const CliRun md = orbvp_cli("diff " + runs());
    BOOST_TEST_REQUIRE(md.code == 0, md.output());
    const json d = json::parse(orbvp_cli("diff " + runs() + " --json").out);
    BOOST_TEST(md.out.find("| descriptor.buffering | synchronized | default | whole_image | --set "
                           "descriptor.buffering=whole_image |") != std::string::npos,
               md.out);
    for (const json& f : d["figures"])
        BOOST_TEST(md.out.find("\n| " + f["figure"].get<std::string>() + " |") != std::string::npos, f["figure"]);
    BOOST_TEST(md.out.find("| figure | A | B | change | change % |") != std::string::npos, md.out);
}

BOOST_AUTO_TEST_CASE(what_is_not_a_pair_of_runs_is_refused) {
    const std::string a = tmp() / "a";
    runs();
    const auto refused = [&](const std::string& args, const std::string& message) {
        const CliRun r = orbvp_cli("diff " + args);
        BOOST_TEST(r.code == 2, args << ": " << r.output());
        BOOST_TEST(r.out.empty(), r.out);
        BOOST_TEST(r.err.find(message) != std::string::npos, r.err);
    };
    refused(a + " " + tmp() / "nowhere", "nowhere/report.json");
    fs::create_directories(tmp().dir / "text");
    std::ofstream(tmp() / "text/report.json") << "not json";
    refused(a + " " + tmp() / "text", "text/report.json: not JSON");
    fs::create_directories(tmp().dir / "partial");
    json report = json::parse(orbvp::test::slurp(a + "/report.json"));
    report["summary"].erase("latency_ms");
    std::ofstream(tmp() / "partial/report.json") << report.dump();
    refused(tmp() / "partial" + " " + a, "partial/report.json: summary.latency_ms: missing");
    report["summary"]["latency_ms"] = "fast";
    std::ofstream(tmp() / "partial/report.json") << report.dump();
    refused(tmp() / "partial" + " " + a, "summary.latency_ms: expected a number");
    fs::create_directories(tmp().dir / "sweep");
    std::ofstream(tmp() / "sweep/.orbvp-output") << R"({"written_by": "orbvp sweep", "files": ["results.json"]})";
    refused(a + " " + tmp() / "sweep", "written by `orbvp sweep`, expected the output folder of `orbvp run`");
    refused(a, "OUT_B");
}
