// What a person at a shell expects of orbvp: "did you mean" for a misspelt command, parameter or
// scenario key; every scenario key settable with --set; bash and zsh completion made from the
// program's own tables (and working in bash); a progress line on a terminal only.
#define BOOST_TEST_MODULE test_cli_usability
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("cli_usability");
    return t;
}

orbvp::test::CliRun orbvp_run(const std::string& args) { return orbvp::test::run_program(ORBVP_BIN, args, tmp()); }

// Runs `script` in bash with the completion script loaded and COMP_WORDS set to `words`; the
// completions, one a line.
std::string complete(const std::string& completion_file, const std::string& words) {
    const std::string sh = tmp() / "complete.sh";
    std::ofstream(sh) << "source '" << completion_file << "'\nCOMP_WORDS=(" << words
                      << ")\nCOMP_CWORD=$((${#COMP_WORDS[@]} - 1))\n_orbvp\nprintf '%s\\n' \"${COMPREPLY[@]}\"\n";
    const auto r = orbvp::test::run_program("bash", "'" + sh + "'", tmp());
    BOOST_TEST(r.code == 0, r.output());
    return r.out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(misspelt_names_get_the_nearest) {
    auto r = orbvp_run("rnu scenarios/default.yaml");
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("unknown command 'rnu' (did you mean 'run'?)") != std::string::npos, r.err);
    r = orbvp_run("run scenarios/default.yaml -o " + (tmp() / "out_bad") + " --set fast.treshold=20");
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("unknown parameter 'fast.treshold' (did you mean 'fast.threshold'?)") != std::string::npos,
               r.err);
    BOOST_TEST(r.err.find("clock.hz") == std::string::npos, r.err);  // not every key any more
    BOOST_TEST(r.err.size() < 400u, r.err);
    r = orbvp_run("run scenarios/default.yaml -o " + (tmp() / "out_bad") + " --set threshold=20");
    BOOST_TEST(r.err.find("did you mean 'fast.threshold'") != std::string::npos, r.err);
    std::ofstream(tmp() / "typo.yaml") << "frames:\n  folder: "
                                       << fs::absolute("scenarios/frames/tum_fr3_office").string() << "\n  cuont: 2\n";
    r = orbvp_run("run " + tmp() / "typo.yaml" + " -o " + (tmp() / "out_bad"));
    BOOST_TEST(r.err.find("typo.yaml:3: unknown key 'frames.cuont' (did you mean 'count'?)") != std::string::npos,
               r.err);
    BOOST_TEST(!fs::exists(tmp() / "out_bad"));
}

BOOST_AUTO_TEST_CASE(scenario_keys_are_settable_with_set) {
    const std::string out = (tmp() / "two");
    auto r = orbvp_run("run scenarios/default.yaml -q -o " + out + " --set frames.count=2 --set frames.repeat=3");
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    const auto report = nlohmann::json::parse(slurp(fs::path(out) / "report.json"));
    BOOST_TEST(report["frames"].size() == 3u);  // the first two frames, cycled to three
    BOOST_TEST(report["frames"][2]["source"] == report["frames"][0]["source"]);
    const std::string small = (tmp() / "small");
    r = orbvp_run("run scenarios/default.yaml -q -o " + small + " --set frames.files=" + orbvp::test::bundled_frame(3) +
                  " --set frames.resize=320x240 --set name=small");
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    const auto s = nlohmann::json::parse(slurp(fs::path(small) / "report.json"));
    BOOST_TEST(s["frames"].size() == 1u);
    BOOST_TEST(s["frames"][0]["source"].get<std::string>().find(
                   fs::path(orbvp::test::bundled_frame(3)).filename().string()) != std::string::npos);
    // A bad value is the --set's, checked as the file's would be, before anything runs.
    r = orbvp_run("run scenarios/default.yaml -o " + (tmp() / "bad_count") + " --set frames.count=0");
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("--set: 'frames.count': expected a positive decimal integer") != std::string::npos, r.err);
    r = orbvp_run("run scenarios/default.yaml -o " + (tmp() / "bad_count") + " --set frames.resize=big");
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("--set: 'frames.resize': expected WxH") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(tmp() / "bad_count"));
}

BOOST_AUTO_TEST_CASE(completion_scripts_from_the_tables) {
    const std::string bash = tmp() / "orbvp.bash", zsh = tmp() / "_orbvp";
    auto r = orbvp_run("completion bash");
    BOOST_REQUIRE(r.code == 0);
    std::ofstream(bash) << r.out;
    r = orbvp_run("completion zsh");
    BOOST_REQUIRE(r.code == 0);
    std::ofstream(zsh) << r.out;
    BOOST_TEST(r.out.rfind("#compdef orbvp\n", 0) == 0u);
    BOOST_TEST(orbvp::test::run_program("bash", "-n '" + bash + "'", tmp()).code == 0);
    const auto params = orbvp_run("params").out;  // every key the table declares
    for (const char* key : {"clock.hz", "fast.threshold", "descriptor.buffering", "driver.irq_timeout_ms"}) {
        BOOST_TEST(params.find(std::string("`") + key + "`") != std::string::npos, key);
        BOOST_TEST(r.out.find(std::string(" ") + key + " ") != std::string::npos, key);
    }
    for (const char* command : {"run", "sweep", "explain", "diff", "uncertainty", "calibrate", "completion"})
        BOOST_TEST(r.out.find(std::string("    ") + command + ")\n") != std::string::npos, command);
    BOOST_TEST(r.out.find("sweep-task") == std::string::npos);

    // In bash itself: commands, a command's options, --set keys, an option's choices.
    BOOST_TEST(complete(bash, "orbvp ru") == "run\n");
    BOOST_TEST(complete(bash, "orbvp sweep --part") == "--partition\n");
    BOOST_TEST(complete(bash, "orbvp sweep --backend ''") == "local\nslurm\n");
    BOOST_TEST(complete(bash, "orbvp run x.yaml --set fast.thr") == "fast.threshold=\n");
    BOOST_TEST(complete(bash, "orbvp run x.yaml --set frames.co") == "frames.count=\n");
    const std::string run_options = complete(bash, "orbvp run -");
    for (const char* o : {"--output", "--set", "--params", "--quiet", "--help"})
        BOOST_TEST(run_options.find(std::string(o) + "\n") != std::string::npos, o);
}

BOOST_AUTO_TEST_CASE(progress_on_a_terminal_only) {
    // The bar shows from the start (not after 2 s) so that 16 frames suffice.
    const std::string args = "run scenarios/default.yaml --set frames.repeat=16 -o ";
    const std::string tty = tmp() / "tty.txt", bin = "ORBVP_PROGRESS_AFTER_S=0 '" + std::string(ORBVP_BIN) + "' ";
    // `script` gives the program a terminal; its output file is what the terminal showed.
    const auto r =
        orbvp::test::run_program("script", "-qec \"" + bin + args + (tmp() / "p_tty") + "\" '" + tty + "'", tmp());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    const std::string shown = slurp(tty);
    BOOST_TEST(shown.find("/16 ") != std::string::npos, shown.substr(0, 400));
    BOOST_TEST(shown.find("ETA ") != std::string::npos);
    BOOST_TEST(shown.find("16/16 100% frames  ETA 0:00") != std::string::npos, shown.substr(0, 400));
    const auto plain = orbvp::test::run_program("env", bin + args + (tmp() / "p_plain"), tmp());  // stderr: a file
    BOOST_REQUIRE(plain.code == 0);
    BOOST_TEST(plain.err.find("ETA") == std::string::npos, plain.err);
    const auto quiet =
        orbvp::test::run_program("script", "-qec \"" + bin + args + (tmp() / "p_quiet") + " -q\" '" + tty + "'", tmp());
    BOOST_TEST(quiet.code == 0);
    BOOST_TEST(slurp(tty).find("ETA") == std::string::npos);
    // The bar changes no output file.
    for (const char* f : {"trace.vcd", "trace.json", "power.csv", "features/frame_0000.csv"})
        BOOST_TEST(slurp(fs::path(tmp() / "p_tty") / f) == slurp(fs::path(tmp() / "p_plain") / f), f);
}
