// `orbvp run` checks everything before it simulates: parameters against the hardware they
// configure, the pyramid against the frames, the technology file, the scenario's keys and
// counts. Each bad input: exit 2, a message `file:line: key: what was expected` (or the
// option that set it), no simulation summary, and no OUTDIR. The bundled data is found from any
// folder.
#define BOOST_TEST_MODULE test_input_checks
#include "tlm/testing/sc_test_main.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "platform/run/run_command.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::CliRun;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("input_checks");
    return t;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string frame(int i) { return orbvp::test::bundled_frame(std::size_t(i)); }

fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = tmp().dir / name;
    std::ofstream(p) << text;
    return p;
}

const std::string kOneFrame = "frames:\n  files:\n    - " + frame(0) + "\n";

// `args` appended to `run SCENARIO -o OUT`: refused before simulating, the message holds every
// one of `needles`, and OUT never appears.
void expect_refused(const std::string& what, const fs::path& scenario, const std::string& args,
                    const std::vector<std::string>& needles) {
    BOOST_TEST_CONTEXT(what) {
        const fs::path out = tmp().dir / ("out_" + what);
        const CliRun r =
            orbvp::test::run_program(ORBVP_BIN, "run " + q(scenario) + " -o " + q(out) + " " + args, tmp());
        BOOST_TEST(r.code == 2);
        for (const auto& n : needles)
            BOOST_TEST(r.output().find(n) != std::string::npos, "'" << n << "' in: " << r.output());
        BOOST_TEST(r.output().find("simulated in") == std::string::npos);
        BOOST_TEST(!fs::exists(out));
    }
}

fs::path technology(const std::string& name, const std::string& pattern, const std::string& replacement) {
    return orbvp::test::technology_variant(tmp(), name, pattern, replacement);
}

}  // namespace

BOOST_AUTO_TEST_CASE(parameters_that_do_not_fit_the_hardware) {
    const fs::path sc = write("one.yaml", kOneFrame);
    expect_refused("levels_beyond_registers", sc, "--set pyramid.levels=9",
                   {"--set pyramid.levels=9: parameter 'pyramid.levels' = '9': expected at most 8"});
    // 8 levels at scale 4: level 7 of a VGA frame would be 0x0 pixels.
    expect_refused("pyramid_too_small", sc, "--set pyramid.levels=8 --set pyramid.scale=4",
                   {frame(0), "pyramid.levels = 8 makes level 7", "expected at least 8x8"});
    expect_refused("ddr_too_small", sc, "--set ddr.size_mb=4 --set frame.max_width=4096 --set frame.max_height=4096",
                   {"--set ddr.size_mb=4: parameter 'ddr.size_mb' = '4': expected at least"});
}

BOOST_AUTO_TEST_CASE(a_bad_technology_file_is_named_with_line_and_key) {
    const fs::path sc = write("one.yaml", kOneFrame);
    expect_refused("tech_missing", sc, "--set power.technology=/nonexistent/tech.yaml",
                   {"technology file /nonexistent/tech.yaml", "no such file"});
    const fs::path syntax = write("syntax.yaml", "device:\n  static_w: [1, 2\n");
    expect_refused("tech_syntax", sc, "--set power.technology=" + q(syntax), {"syntax.yaml:", "YAML syntax error"});
    const fs::path twice =
        technology("twice.yaml", "(\ndevice:\n)", "$1  static_w: {value: 9, assumption: \"again\"}\n");
    expect_refused("tech_twice", sc, "--set power.technology=" + q(twice),
                   {"twice.yaml:", "key 'device.static_w': given twice (first at line"});
    const fs::path word = technology("word.yaml", "toggle_rate: \\{value: [0-9.]+", "toggle_rate: {value: abc");
    expect_refused("tech_word", sc, "--set power.technology=" + q(word),
                   {"word.yaml:", "key 'logic.toggle_rate': expected a number"});
}

BOOST_AUTO_TEST_CASE(scenario_keys_and_counts) {
    const std::string folder = "frames:\n  folder: " + fs::absolute("scenarios/frames/tum_fr3_office").string() + "\n";
    const fs::path twice = write("twice.yaml", folder + "parameters:\n  fast.threshold: 20\n  fast.threshold: 30\n");
    expect_refused("duplicate_parameter", twice, "",
                   {"twice.yaml:5: 'parameters.fast.threshold': given twice (first at line 4)"});
    const fs::path top = write("top.yaml", "name: a\n" + folder + "name: b\n");
    expect_refused("duplicate_name", top, "", {"top.yaml:4: 'name': given twice (first at line 1)"});
    const fs::path key = write("key.yaml", "? [a, b]\n: 1\n" + folder);
    expect_refused("structured_key", key, "", {"key.yaml:1:", "a key must be plain text"});
    const fs::path entry = write("entry.yaml", "frames:\n  files:\n    - [a, b]\n");
    expect_refused("list_entry", entry, "", {"entry.yaml:3: 'frames.files': expected a path in each item, not a list"});
    // Found by the fuzzer (tests/fuzz/corpus/scenario/nested_file_list.yaml): a list in a flow list.
    const fs::path nested = write("nested.yaml", "name: n\nframes:\n  files: [[a.png], b.png]\n");
    expect_refused("nested_list", nested, "",
                   {"nested.yaml:3: 'frames.files': expected a path in each item, not a list"});
    const fs::path map_entry = write("map_entry.yaml", "frames:\n  files:\n    - {a: b}\n");
    expect_refused("map_entry", map_entry, "",
                   {"map_entry.yaml:3: 'frames.files': expected a path in each item, not a mapping"});
    const fs::path many = write("many.yaml", folder + "  count: 18\n");
    expect_refused("count_above_frames", many, "", {"many.yaml:3: 'frames.count' = 18: expected at most 17"});
    const fs::path octal = write("octal.yaml", kOneFrame + "  count: 0x1\n");
    expect_refused("count_not_decimal", octal, "",
                   {"octal.yaml:4: 'frames.count': expected a positive decimal integer"});
}

BOOST_AUTO_TEST_CASE(leading_zeros_are_decimal) {
    const fs::path sc = write("zeros.yaml", kOneFrame + "  count: 01\nparameters:\n  fast.threshold: 020\n");
    const fs::path out = tmp().dir / "zeros_out";
    const CliRun r = orbvp::test::run_program(ORBVP_BIN, "run " + q(sc) + " -o " + q(out), tmp());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    std::ifstream in(out / "report.json");
    const auto report = nlohmann::json::parse(in);
    BOOST_TEST(report["parameters"]["fast.threshold"].get<int>() == 20);
    BOOST_TEST(report["frames"].size() == 1u);
}

// A relative power.technology in a scenario is relative to the scenario's folder (as its frames
// are), one given with --set to the current folder; tried from a folder that is neither.
BOOST_AUTO_TEST_CASE(technology_path_relative_to_the_scenario) {
    const fs::path project = tmp().dir / "project";
    fs::create_directories(project / "tech");
    fs::copy_file("scenarios/tech/stratix_v.yaml", project / "tech" / "mine.yaml",
                  fs::copy_options::overwrite_existing);
    std::ofstream(project / "sc.yaml") << kOneFrame << "parameters:\n  power.technology: tech/mine.yaml\n";
    const fs::path cwd = tmp().dir / "cwd";
    fs::create_directories(cwd);
    const CliRun r =
        orbvp::test::run_program(ORBVP_BIN, "run " + q(project / "sc.yaml") + " -o out_tech", tmp(), cwd.string());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    std::ifstream in(cwd / "out_tech" / "report.json");
    const auto report = nlohmann::json::parse(in);
    BOOST_TEST(fs::equivalent(report["technology"]["file"].get<std::string>(), project / "tech" / "mine.yaml"));
    // The same relative name from --set is the current folder's: not there, so refused.
    expect_refused("tech_set_relative", project / "sc.yaml", "--set power.technology=tech/mine.yaml",
                   {"technology file tech/mine.yaml", "no such file"});
    // A missing one named in the scenario: its resolved path and the scenario's line.
    std::ofstream(project / "missing.yaml") << kOneFrame << "parameters:\n  power.technology: tech/none.yaml\n";
    expect_refused("tech_relative_missing", project / "missing.yaml", "",
                   {"missing.yaml:5: power.technology: technology file " + (project / "tech" / "none.yaml").string(),
                    "no such file"});
}

BOOST_AUTO_TEST_CASE(runs_from_any_folder) {
    // The bundled scenario by name and the bundled technology file, from a folder that has neither.
    const fs::path elsewhere = tmp().dir / "elsewhere";
    fs::create_directories(elsewhere);
    const CliRun r = orbvp::test::run_program(ORBVP_BIN, "run default -o out1", tmp(), elsewhere.string());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    std::ifstream in(elsewhere / "out1" / "report.json");
    const auto report = nlohmann::json::parse(in);
    BOOST_TEST(report["frames"].size() == 8u);
    BOOST_TEST(fs::path(report["resources"]["technology"].get<std::string>()).filename() == "stratix_v.yaml");
    const CliRun none = orbvp::test::run_program(ORBVP_BIN, "run no_such_scenario -o out2", tmp(), elsewhere.string());
    BOOST_TEST(none.code == 2);
    BOOST_TEST(none.output().find("no_such_scenario: no such scenario file") != std::string::npos, none.output());
    BOOST_TEST(!fs::exists(elsewhere / "out2"));
}

// An exception inside a SystemC process (here a team's ARM task failing on its second frame)
// ends the simulation cleanly: run_scenario returns 2 with the process, the simulated time and
// the reason, and leaves no OUTDIR. (The only simulation of this test process.)
BOOST_AUTO_TEST_CASE(an_exception_in_a_process_ends_the_run_cleanly) {
    const fs::path sc = write("two.yaml", kOneFrame + "    - " + frame(1) + "\n");
    const fs::path out = tmp().dir / "thrown_out";
    std::ostringstream err;
    std::streambuf* const old = std::cerr.rdbuf(err.rdbuf());
    const int code = orbvp::run_scenario({sc.string(), out.string(), {}, {}, {}, {}}, [](orbvp::TaskContext& t) {
        orbvp::sw::OrbDriver orb = t.driver();
        orb.probe();
        throw std::runtime_error("the driver gave up");
    });
    std::cerr.rdbuf(old);
    BOOST_TEST(code == 2);
    BOOST_TEST(err.str().find("the simulation stopped: soc.cpu0 at ") != std::string::npos, err.str());
    BOOST_TEST(err.str().find("the driver gave up") != std::string::npos, err.str());
    BOOST_TEST(!fs::exists(out));
}

// -q and -v on every command: -q leaves stdout empty (errors still on stderr), -v says what
// was checked; the data of params stays.
BOOST_AUTO_TEST_CASE(quiet_and_verbose) {
    const fs::path sc = write("one.yaml", kOneFrame);
    const CliRun quiet =
        orbvp::test::run_program(ORBVP_BIN, "run " + q(sc) + " -q -o " + q(tmp().dir / "q_out"), tmp());
    BOOST_TEST(quiet.code == 0, quiet.output());
    BOOST_TEST(quiet.out.empty(), quiet.out);
    BOOST_TEST(fs::is_regular_file(tmp().dir / "q_out" / "report.json"));
    const CliRun loud = orbvp::test::run_program(ORBVP_BIN, "run " + q(sc) + " -v -o " + q(tmp().dir / "v_out"), tmp());
    BOOST_TEST(loud.code == 0, loud.output());
    BOOST_TEST(loud.out.find("parameters checked, technology ") != std::string::npos, loud.out);
    BOOST_TEST(loud.out.find("simulated in") != std::string::npos, loud.out);
    const CliRun both =
        orbvp::test::run_program(ORBVP_BIN, "run " + q(sc) + " -q -v -o " + q(tmp().dir / "qv_out"), tmp());
    BOOST_TEST(both.code == 2);
    BOOST_TEST(!fs::exists(tmp().dir / "qv_out"));
    const CliRun extract =
        orbvp::test::run_program(ORBVP_BIN, "extract " + q(frame(0)) + " --quiet -o " + q(tmp().dir / "q.csv"), tmp());
    BOOST_TEST(extract.code == 0, extract.output());
    BOOST_TEST(extract.out.empty(), extract.out);
    const CliRun refused = orbvp::test::run_program(ORBVP_BIN, "run " + q(sc) + " -q --set bogus=1", tmp());
    BOOST_TEST(refused.code == 2);
    BOOST_TEST(refused.err.find("unknown parameter 'bogus'") != std::string::npos, refused.err);
    const CliRun params = orbvp::test::run_program(ORBVP_BIN, "params -q", tmp());
    BOOST_TEST(params.out.find("| `pyramid.levels` |") != std::string::npos);
}
