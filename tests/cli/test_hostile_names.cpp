// No name a user types is ever executed. Every command runs as a user would run it, from a
// working folder whose own name holds a quote, on inputs (scenario, sweep and calibration specs,
// images) and into outputs named with quotes, backticks, $( ), ';', spaces, a newline and
// non-ASCII, and with a scenario `name:` of the same kind. Each name's command, if anything
// ran it, would create the file $ORBVP_PWNED. Every command must succeed with its outputs where
// they belong, leave every other file of the user's as it was, leave nothing else behind (not
// even in the temporary folder) and run nothing.
#define BOOST_TEST_MODULE test_hostile_names
#include "tlm/testing/sc_test_main.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "platform/host/child_process.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("hostile_names");
    return t;
}

// The user's home: dotfiles and a thesis beside the working folder `thesis'22`, which an
// unquoted path would cut at its quote.
struct Home {
    fs::path root = tmp().dir / "home", cwd = root / "thesis'22", temp = tmp().dir / "tmp", pwned = tmp().dir / "PWNED";
    Home() {
        fs::create_directories(cwd);
        fs::create_directories(temp);
        std::ofstream(root / ".bashrc") << "export PATH=$HOME/bin:$PATH\n";
        std::ofstream(root / "thesis") << "chapter 1\n";
        std::ofstream(cwd / ".bashrc") << "alias ll='ls -l'\n";
        std::ofstream(cwd / "bashrc") << "not a dotfile\n";
        // The children see these: names' commands aim at PWNED, and gnuplot's private folder is
        // made in `temp`, where the test can see that nothing stays.
        ::setenv("ORBVP_PWNED", pwned.c_str(), 1);
        ::setenv("TMPDIR", temp.c_str(), 1);
    }
};

const Home& home() {
    static const Home h;
    return h;
}

const std::vector<std::string> kNames = {
    "bashrc'backup",
    "x\n!touch $ORBVP_PWNED #",
    "sw`touch $ORBVP_PWNED`x",
    "$(touch $ORBVP_PWNED)",
    "a; touch $ORBVP_PWNED",
    "x'; system \"touch $ORBVP_PWNED\"; print '",
    "na\xC3\xAFve r\xC3\xA9sum\xC3\xA9 \\ \"q\" @m",
};

struct Exit {
    int code = -1;
    std::string output;
};

// orbvp with `args` as they are (no shell), in the user's working folder.
Exit run(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {ORBVP_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string log = tmp() / "orbvp.log";
    std::string error;
    const int pid = orbvp::start_child(argv, log, log, -1, error, home().cwd.string());
    BOOST_TEST_REQUIRE(pid > 0, error);
    Exit e;
    e.code = orbvp::wait_child(pid, "orbvp").code;
    e.output = slurp(log);
    return e;
}

// Every path below the home and the temporary folder with its bytes ("<dir>" for a folder).
std::map<std::string, std::string> snapshot() {
    std::map<std::string, std::string> s;
    for (const fs::path& top : {home().root, home().temp})
        for (const auto& e : fs::recursive_directory_iterator(top))
            s[e.path().string()] = e.is_directory() ? "<dir>" : slurp(e.path());
    return s;
}

// Runs the command and checks it succeeded, ran nothing, and changed only what lies below
// `outputs` (paths in the working folder), each of which it made.
void safely(const std::vector<std::string>& args, const std::vector<std::string>& outputs) {
    const auto before = snapshot();
    const Exit e = run(args);
    BOOST_TEST(e.code == 0, args.front() << " " << args.at(1) << ": " << e.output);
    BOOST_TEST(!fs::exists(home().pwned), args.front() << ": a name's command ran");
    fs::remove(home().pwned);
    auto below_output = [&](const std::string& path) {
        for (const auto& o : outputs) {
            const std::string out = (home().cwd / o).lexically_normal().string();
            if (path == out || path.rfind(out + "/", 0) == 0) return true;
        }
        return false;
    };
    const auto after = snapshot();
    for (const auto& [path, bytes] : before)
        if (!below_output(path)) {
            BOOST_TEST(after.count(path), args.front() << ": removed " << path);
            BOOST_TEST((after.count(path) && after.at(path) == bytes), args.front() << ": changed " << path);
        }
    for (const auto& [path, bytes] : after)
        if (!before.count(path) && !below_output(path)) {
            // a parent folder created for an output
            bool holds_output = false;
            for (const auto& o : outputs)
                holds_output = holds_output || (home().cwd / o).string().rfind(path + "/", 0) == 0;
            BOOST_TEST(holds_output, args.front() << ": left " << path);
        }
    for (const auto& o : outputs) BOOST_TEST(fs::exists(home().cwd / o), args.front() << ": no " << o);
}

// `text` as a YAML double-quoted scalar, which holds every byte (a newline as \n).
std::string yaml_quoted(const std::string& text) {
    std::string q = "\"";
    for (char c : text)
        q += c == '\n' ? std::string("\\n") : c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    return q + "\"";
}

// In the working folder: `file` holding `text`.
void write(const std::string& file, const std::string& text) { std::ofstream(home().cwd / file) << text; }

// NAME.yaml: a one-frame scenario whose `name:` is NAME too.
void scenario_file(const std::string& name) {
    write(name + ".yaml",
          "name: " + yaml_quoted(name) + "\nframes:\n  files:\n    - " + orbvp::test::bundled_frame(0) + "\n");
}

void fresh_outputs() {
    for (const auto& e : fs::directory_iterator(home().cwd)) {
        const std::string n = e.path().filename().string();
        if (n != ".bashrc" && n != "bashrc") fs::remove_all(e.path());
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(run_and_explain) {
    for (const auto& name : kNames) {
        fresh_outputs();
        scenario_file(name);
        safely({"run", name + ".yaml", "-o", name}, {name});
        for (const char* f : {"report.json", "power.png", "timeline.png", "trace.json", "features/frame_0000.csv"})
            BOOST_TEST(fs::is_regular_file(home().cwd / name / f), name << ": no " << f);
        // The default OUTDIR, out/NAME.
        safely({"run", name + ".yaml"}, {"out"});
        BOOST_TEST(fs::is_regular_file(home().cwd / "out" / name / "power.png"), name);
        const Exit e = run({"explain", name});
        BOOST_TEST(e.code == 0, e.output);
        BOOST_TEST(e.output.find("| command |") != std::string::npos, e.output);
    }
}

BOOST_AUTO_TEST_CASE(extract_and_wordlength) {
    for (const auto& name : kNames) {
        fresh_outputs();
        fs::copy_file(orbvp::test::bundled_frame(0), home().cwd / (name + ".png"));
        safely({"extract", name + ".png", "-o", name + ".csv"}, {name + ".csv", name + ".json"});
        safely({"wordlength", name + ".png", "-o", name + " wl"}, {name + " wl"});
        BOOST_TEST(fs::is_regular_file(home().cwd / (name + " wl") / "wordlength.png"), name);
    }
}

BOOST_AUTO_TEST_CASE(sweep) {
    for (const auto& name : kNames) {
        fresh_outputs();
        scenario_file(name);
        write(name + " spec.yaml",
              "scenario: " + yaml_quoted(name + ".yaml") + "\ngrid:\n  clock.hz: [150e6, 200e6]\n");
        safely({"sweep", name + " spec.yaml", "-o", name + " sweep", "-j", "2"}, {name + " sweep"});
        for (const char* f : {"results.csv", "pareto.png", "clock.hz.png", "plots/pareto.gp"})
            BOOST_TEST(fs::is_regular_file(home().cwd / (name + " sweep") / f), name << ": no " << f);
    }
}

BOOST_AUTO_TEST_CASE(calibrate) {
    // Each calibration is some twenty runs: the names that broke gnuplot's lines and quotes.
    for (const auto& name : {kNames[1], kNames[5]}) {
        fresh_outputs();
        scenario_file(name);
        write(name + " cal.yaml", "scenario: " + yaml_quoted(name + ".yaml") +
                                      "\nfit:\n  clock.hz: {min: 100e6, max: 400e6, start: 200e6}\n"
                                      "measurements:\n  - name: m\n    latency_ms: 5.0\n");
        safely({"calibrate", name + " cal.yaml", "-o", name + " cal"}, {name + " cal"});
        BOOST_TEST(fs::is_regular_file(home().cwd / (name + " cal") / "calibration.json"), name);
    }
}
