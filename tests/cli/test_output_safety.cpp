// Outputs never cost the user a file. The command line as a user runs it: `orbvp run` and
// `orbvp extract` refuse every output location that would replace something orbvp did not write
// (exit 2, a message naming it, the folder byte for byte as before), and replace their own
// earlier output whole. In-process: the swap keeps the earlier output until the new one is
// complete, and a signal removes the temporary tree (a child process is killed for real).
#define BOOST_TEST_MODULE test_output_safety
#include "tlm/testing/sc_test_main.hpp"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "platform/config/scenario.hpp"
#include "platform/host/input_error.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/output/output_lock.hpp"
#include "platform/soc/soc_config.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::CliRun;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("output_safety");
    return t;
}

CliRun run(const std::string& args, const std::string& cwd = "") {
    return orbvp::test::run_program(ORBVP_BIN, args, tmp(), cwd);
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string frame(int i) { return orbvp::test::bundled_frame(std::size_t(i)); }

// A scenario of `frames` bundled frames, with `extra` lines (e.g. a name) before them.
fs::path scenario(const std::string& file, int frames = 1, const std::string& extra = "") {
    std::string text = extra + "frames:\n  files:\n";
    for (int i = 0; i < frames; ++i) text += "    - " + frame(i) + "\n";
    const fs::path p = tmp().dir / file;
    std::ofstream(p) << text;
    return p;
}

// Every file below `dir` (and `dir` itself when a file) with its bytes: "nothing destroyed"
// means the same snapshot before and after.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> s;
    if (fs::is_regular_file(dir)) s[""] = slurp(dir);
    if (fs::is_directory(dir))
        for (const auto& e : fs::recursive_directory_iterator(dir))
            s[e.path().lexically_relative(dir).string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
    return s;
}

// A folder of the user's: a file and a sub-folder with a file.
fs::path users_folder(const std::string& name) {
    const fs::path d = tmp().dir / name;
    fs::create_directories(d / "sub");
    std::ofstream(d / "precious.txt") << "the user's data\n";
    std::ofstream(d / "sub" / "more.txt") << "more of it\n";
    return d;
}

bool has_temporary(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".orbvp-") != std::string::npos) return true;
    return false;
}

// Refused with exit 2 and `needle` in the message; `guarded` is byte for byte as before.
void expect_refused(const std::string& args, const std::string& needle, const fs::path& guarded,
                    const std::string& cwd = "") {
    BOOST_TEST_CONTEXT(args) {
        const auto before = snapshot(guarded);
        const CliRun r = run(args, cwd);
        BOOST_TEST(r.code == 2);
        BOOST_TEST(r.output().find(needle) != std::string::npos, "message: " << r.output());
        BOOST_TEST((snapshot(guarded) == before));
    }
}

// A process that no longer exists, for stale temporary names.
pid_t dead_pid() {
    const pid_t p = ::fork();
    if (p == 0) ::_exit(0);
    ::waitpid(p, nullptr, 0);
    return p;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(run_command)

BOOST_AUTO_TEST_CASE(a_folder_of_the_users_is_refused) {
    const fs::path sc = scenario("one.yaml");
    const fs::path mine = users_folder("mydir");
    expect_refused("run " + q(sc) + " -o " + q(mine), "is not an orbvp output", mine);
    expect_refused("run " + q(sc) + " -o " + q(mine.string() + "/"), "is not an orbvp output", mine);
    const fs::path file = tmp().dir / "a_file";
    std::ofstream(file) << "keep me\n";
    expect_refused("run " + q(sc) + " -o " + q(file), "exists and is not a folder", file);
    expect_refused("run " + q(sc) + " -o " + q(file / "sub"), "is not a folder", file);
}

BOOST_AUTO_TEST_CASE(the_current_folder_and_the_root_are_refused) {
    const fs::path sc = scenario("one.yaml");
    const fs::path here = users_folder("here");
    expect_refused("run " + q(sc) + " -o .", "is the current folder or contains it", here, here.string());
    expect_refused("run " + q(sc) + " -o ..", "is the current folder or contains it", here, (here / "sub").string());
    expect_refused("run " + q(sc) + " -o /", "is the root folder", here);
    BOOST_TEST(!has_temporary(tmp().dir));
}

BOOST_AUTO_TEST_CASE(an_unwritable_place_is_refused_before_simulating) {
    const fs::path sc = scenario("one.yaml");
    // Tests may run as root, whom no permission bit stops: sysfs refuses new folders to everyone.
    const fs::path where = "/sys/orbvp_unwritable/out";
    const CliRun r = run("run " + q(sc) + " -o " + q(where));
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.output().find("cannot create") != std::string::npos, r.output());
    BOOST_TEST(r.output().find("frames,") == std::string::npos);  // the simulation never ran
    BOOST_TEST(!fs::exists(where));
}

BOOST_AUTO_TEST_CASE(a_scenario_name_is_a_name_not_a_path) {
    const fs::path victim = users_folder("victim");
    const fs::path cwd = tmp().dir / "names";
    fs::create_directories(cwd / "out");
    std::ofstream(cwd / "out" / "keep.txt") << "keep\n";
    int i = 0;
    for (const std::string name : {"'../../victim'", "''"}) {
        const fs::path sc = scenario("name" + std::to_string(i++) + ".yaml", 1, "name: " + name + "\n");
        expect_refused("run " + q(sc), sc.filename().string() + ":1: 'name'", victim, cwd.string());
        BOOST_TEST((snapshot(cwd) == std::map<std::string, std::string>{{"out", "<dir>"}, {"out/keep.txt", "keep\n"}}));
    }
    // The other shapes of a path, through the same parser the program uses.
    for (const std::string name : {"'.'", "'..'", "'a/b'", "\"nul\\0here\""}) {
        const fs::path sc = scenario("name" + std::to_string(i++) + ".yaml", 1, "name: " + name + "\n");
        BOOST_TEST_CONTEXT(name) {
            try {
                orbvp::load_scenario(sc.string(), {}, &orbvp::SocConfig::declare);
                BOOST_ERROR("accepted");
            } catch (const orbvp::ParamError& e) {
                BOOST_TEST(std::string(e.what()).find(sc.filename().string() + ":1: 'name'") != std::string::npos,
                           e.what());
            }
        }
    }
    // A plain name goes to out/NAME.
    const fs::path sc = scenario("plain.yaml", 1, "name: plain\n");
    const CliRun r = run("run " + q(sc), cwd.string());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    BOOST_TEST(fs::is_regular_file(cwd / "out" / "plain" / "report.json"));
    BOOST_TEST(slurp(cwd / "out" / "keep.txt") == "keep\n");
}

BOOST_AUTO_TEST_CASE(an_earlier_output_is_replaced_whole) {
    const fs::path two = scenario("two.yaml", 2), one = scenario("one.yaml", 1);
    const fs::path out = tmp().dir / "again";
    BOOST_TEST_REQUIRE(run("run " + q(two) + " -o " + q(out)).code == 0);
    BOOST_TEST(fs::is_regular_file(out / "features" / "frame_0001.csv"));
    const auto marker = nlohmann::json::parse(slurp(out / orbvp::kOutputMarker));
    BOOST_TEST(marker["written_by"] == "orbvp run");
    const auto listed = marker["files"].get<std::vector<std::string>>();
    BOOST_TEST((std::find(listed.begin(), listed.end(), "report.json") != listed.end()));
    BOOST_TEST((std::find(listed.begin(), listed.end(), "features/frame_0001.csv") != listed.end()));
    // Trailing slash, same folder: the one-frame run replaces the two-frame output entirely.
    const CliRun r = run("run " + q(one) + " -o " + q(out.string() + "/"));
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    BOOST_TEST(fs::is_regular_file(out / "features" / "frame_0000.csv"));
    BOOST_TEST(!fs::exists(out / "features" / "frame_0001.csv"));
    BOOST_TEST(!has_temporary(tmp().dir));
    // A file the user put into it makes it the user's again: refused, nothing touched.
    std::ofstream(out / "features" / "my_notes.txt") << "mine\n";
    expect_refused("run " + q(one) + " -o " + q(out), "features/my_notes.txt", out);
}

BOOST_AUTO_TEST_CASE(a_failed_run_leaves_the_earlier_output) {
    const fs::path one = scenario("one.yaml", 1);
    const fs::path out = tmp().dir / "kept";
    BOOST_TEST_REQUIRE(run("run " + q(one) + " -o " + q(out)).code == 0);
    // A frame that cannot be decoded fails the run after the output location was taken.
    const fs::path broken = tmp().dir / "broken.png";
    std::ofstream(broken) << "not a png";
    const fs::path sc = tmp().dir / "broken.yaml";
    std::ofstream(sc) << "frames:\n  files:\n    - " << frame(0) << "\n    - " << broken.string() << "\n";
    expect_refused("run " + q(sc) + " -o " + q(out), "broken.png", out);
    BOOST_TEST(!has_temporary(tmp().dir));
}

BOOST_AUTO_TEST_CASE(stale_temporary_trees_of_dead_runs_are_removed) {
    const fs::path one = scenario("one.yaml", 1);
    const fs::path dir = tmp().dir / "stale";
    fs::create_directories(dir);
    const std::string pid = std::to_string(dead_pid());
    const fs::path stale = dir / (".out.orbvp-tmp." + pid), unmarked = dir / (".x.orbvp-tmp." + pid);
    fs::create_directories(stale / "features");
    std::ofstream(stale / orbvp::kOutputMarker) << R"({"written_by": "orbvp", "files": []})";
    fs::create_directories(unmarked);  // no marker: not orbvp's, left alone
    std::ofstream(unmarked / "data.txt") << "x\n";
    const fs::path live = dir / (".y.orbvp-tmp." + std::to_string(::getpid()));  // a run still going
    fs::create_directories(live);
    std::ofstream(live / orbvp::kOutputMarker) << R"({"written_by": "orbvp", "files": []})";
    BOOST_TEST_REQUIRE(run("run " + q(one) + " -o " + q(dir / "out")).code == 0);
    BOOST_TEST(!fs::exists(stale));
    BOOST_TEST(fs::is_regular_file(unmarked / "data.txt"));
    BOOST_TEST(fs::exists(live));
}

BOOST_AUTO_TEST_CASE(each_command_replaces_only_its_own_output) {
    const fs::path one = scenario("one.yaml");
    const fs::path ran = tmp().dir / "owned_run", studied = tmp().dir / "owned_wordlength";
    BOOST_TEST_REQUIRE(run("run " + q(one) + " -o " + q(ran)).code == 0);
    BOOST_TEST_REQUIRE(run("wordlength " + frame(0) + " -o " + q(studied)).code == 0);
    BOOST_TEST(nlohmann::json::parse(slurp(studied / orbvp::kOutputMarker))["written_by"] == "orbvp wordlength");
    expect_refused("wordlength " + frame(0) + " -o " + q(ran),
                   "was written by `orbvp run`; `orbvp wordlength` replaces only", ran);
    expect_refused("run " + q(one) + " -o " + q(studied), "was written by `orbvp wordlength`", studied);
    const fs::path cal = tmp().dir / "cal.yaml";
    std::ofstream(cal) << "scenario: one.yaml\nfit:\n  clock.hz: {min: 100e6, max: 400e6}\nmeasurements:\n  - name: "
                          "m\n    latency_ms: 5\n";
    expect_refused("calibrate " + q(cal) + " -o " + q(ran), "was written by `orbvp run`; `orbvp calibrate`", ran);
    // A sweep's folder, named as such (not "no marker").
    const fs::path swept = tmp().dir / "owned_sweep";
    fs::create_directories(swept);
    std::ofstream(swept / orbvp::kOutputMarker) << R"({"written_by": "orbvp sweep", "files": ["results.csv"]})";
    std::ofstream(swept / "results.csv") << "x\n";
    expect_refused("run " + q(one) + " -o " + q(swept), "was written by `orbvp sweep`", swept);
    // An output of a version whose marker named no command is its command's by what it holds.
    const fs::path legacy = tmp().dir / "legacy";
    fs::create_directories(legacy);
    std::ofstream(legacy / orbvp::kOutputMarker) << R"({"written_by": "orbvp", "files": ["report.json"]})";
    std::ofstream(legacy / "report.json") << "{}\n";
    expect_refused("wordlength " + frame(0) + " -o " + q(legacy), "an orbvp command other than `orbvp wordlength`",
                   legacy);
    const CliRun r = run("run " + q(one) + " -o " + q(legacy));
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(nlohmann::json::parse(slurp(legacy / orbvp::kOutputMarker))["written_by"] == "orbvp run");
}

BOOST_AUTO_TEST_CASE(a_live_writer_keeps_its_output) {
    const fs::path one = scenario("one.yaml");
    const fs::path out = tmp().dir / "locked";
    BOOST_TEST_REQUIRE(run("run " + q(one) + " -o " + q(out)).code == 0);
    {
        const orbvp::OutputLock live(out);  // as a run writing it now holds it
        expect_refused("run " + q(one) + " -o " + q(out),
                       "another orbvp (pid " + std::to_string(::getpid()) + ") is writing this output now", out);
        expect_refused("run " + q(one) + " -o " + q(out.string() + "/"), "is writing this output now", out);
    }
    // The lock file of a run killed beyond cleanup: nobody holds it, the next run takes it over.
    const fs::path stale = tmp().dir / ".locked.orbvp-lock";
    std::ofstream(stale) << dead_pid() << "\n";
    const CliRun r = run("run " + q(one) + " -o " + q(out));
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(!fs::exists(stale));
    BOOST_TEST(!has_temporary(tmp().dir));
}

BOOST_AUTO_TEST_CASE(a_read_only_earlier_output_is_refused_before_the_run) {
    const fs::path one = scenario("one.yaml");
    const fs::path out = tmp().dir / "read_only";
    BOOST_TEST_REQUIRE(run("run " + q(one) + " -o " + q(out)).code == 0);
    fs::permissions(out / "features", fs::perms::owner_write, fs::perm_options::remove);
    if (::geteuid() != 0)  // root removes it all the same: nothing to refuse
        expect_refused("run " + q(one) + " -o " + q(out), "features: is read-only", out);
    else BOOST_TEST(run("run " + q(one) + " -o " + q(out)).code == 0);
    fs::permissions(out / "features", fs::perms::owner_write, fs::perm_options::add);
    BOOST_TEST(!has_temporary(tmp().dir));
}

BOOST_AUTO_TEST_CASE(an_empty_output_path_is_refused) {
    const fs::path one = scenario("one.yaml");
    const fs::path here = users_folder("empty_o");
    expect_refused("run " + q(one) + " -o ''", "an empty path", here, here.string());
    BOOST_TEST(!fs::exists(here / "out"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(extract_command)

const std::string kImage = "tests/data/tum_fr1_desk/01.png";

BOOST_AUTO_TEST_CASE(never_replaces_a_folder_the_input_or_a_users_file) {
    const fs::path dir = tmp().dir / "extract";
    fs::create_directories(dir);
    const fs::path image = dir / "in.png";
    fs::copy_file(kImage, image);
    const fs::path mine = users_folder("extract/mine");
    expect_refused("extract " + q(image) + " -o " + q(image), "is the input", dir);
    expect_refused("extract " + q(image) + " -o " + q(mine), "is a folder", dir);
    std::ofstream(dir / "notes.csv") << "my own table\n";
    expect_refused("extract " + q(image) + " -o " + q(dir / "notes.csv"), "was not written by orbvp", dir);
    std::ofstream(dir / "side.json") << "{}\n";  // the sidecar's name is taken by the user's file
    expect_refused("extract " + q(image) + " -o " + q(dir / "side.csv"), "side.json: exists and was not written", dir);
    expect_refused("extract " + q(image) + " -o /sys/orbvp_unwritable/f.csv", "cannot create", dir);
    expect_refused("extract " + q(image) + " -o " + q(dir.string() + "/newdir/"), "names a folder", dir);
}

BOOST_AUTO_TEST_CASE(replaces_its_own_earlier_pair) {
    const fs::path dir = tmp().dir / "extract_again";
    fs::create_directories(dir);
    const CliRun a = run("extract " + kImage + " -o " + q(dir / "f.csv"));
    BOOST_TEST_REQUIRE(a.code == 0, a.output());
    const std::string first = slurp(dir / "f.csv");
    const CliRun b = run("extract " + kImage + " --set fast.threshold=40 -o " + q(dir / "f.csv"));
    BOOST_TEST_REQUIRE(b.code == 0, b.output());
    BOOST_TEST(slurp(dir / "f.csv") != first);
    BOOST_TEST(nlohmann::json::parse(slurp(dir / "f.json"))["parameters"]["fast.threshold"] == 40);
    BOOST_TEST((snapshot(dir).size() == 2u));  // f.csv, f.json: no temporary left
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(atomic_output)

// What `orbvp run` takes (C++17 returns the uncopyable object in place).
orbvp::AtomicOutput run_output(const std::string& target) {
    return orbvp::AtomicOutput(target, "orbvp run", "report.json");
}

void write_output(const orbvp::AtomicOutput& out, const std::string& text) {
    fs::create_directories(out.staging() + "/features");
    orbvp::write_text_file(out.staging() + "/report.json", text);
}

BOOST_AUTO_TEST_CASE(the_earlier_output_stays_until_the_new_one_is_whole) {
    const fs::path target = tmp().dir / "swap";
    {
        orbvp::AtomicOutput out = run_output(target.string());
        write_output(out, "first");
        out.commit();
    }
    {
        orbvp::AtomicOutput out = run_output(target.string() + "/");
        BOOST_TEST(out.target() == target.string());
        write_output(out, "second, never committed");
        BOOST_TEST(slurp(target / "report.json") == "first");
    }  // a failure: destroyed uncommitted
    BOOST_TEST(slurp(target / "report.json") == "first");
    {
        orbvp::AtomicOutput out = run_output(target.string());
        write_output(out, "third");
        out.commit();
    }
    BOOST_TEST(slurp(target / "report.json") == "third");
    BOOST_TEST(!has_temporary(tmp().dir));
}

// A child process takes an output, is killed by `sig` while writing; the parent checks that it
// died of the signal, that no temporary tree is left and that the earlier output is intact.
void killed_while_writing(int sig) {
    const fs::path target = tmp().dir / ("killed" + std::to_string(sig));
    {
        orbvp::AtomicOutput out = run_output(target.string());
        write_output(out, "earlier");
        out.commit();
    }
    const pid_t child = ::fork();
    if (child == 0) {
        orbvp::AtomicOutput out = run_output(target.string());
        write_output(out, "never finished");
        ::kill(::getpid(), sig);
        ::_exit(0);  // not reached: the signal's default action ends the process
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    BOOST_TEST(WIFSIGNALED(status));
    BOOST_TEST((WIFSIGNALED(status) && WTERMSIG(status) == sig));
    BOOST_TEST(!has_temporary(tmp().dir));
    BOOST_TEST(slurp(target / "report.json") == "earlier");
}

BOOST_AUTO_TEST_CASE(sigint_and_sigterm_remove_the_temporary_tree) {
    killed_while_writing(SIGINT);
    killed_while_writing(SIGTERM);
}

BOOST_AUTO_TEST_CASE(a_signal_removes_the_folders_made_for_the_output) {
    const fs::path made = tmp().dir / "made";
    const pid_t child = ::fork();
    if (child == 0) {
        orbvp::AtomicOutput out = run_output((made / "a" / "b" / "out").string());
        write_output(out, "never finished");
        ::kill(::getpid(), SIGINT);
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    BOOST_TEST((WIFSIGNALED(status) && WTERMSIG(status) == SIGINT));
    BOOST_TEST(!fs::exists(made));
    BOOST_TEST(!has_temporary(tmp().dir));
}

BOOST_AUTO_TEST_CASE(an_empty_folder_is_taken_a_full_one_refused) {
    const fs::path empty = tmp().dir / "empty";
    fs::create_directories(empty);
    {
        orbvp::AtomicOutput out = run_output(empty.string());
        write_output(out, "x");
        out.commit();
    }
    BOOST_TEST(fs::is_regular_file(empty / "report.json"));
    const fs::path mine = users_folder("full");
    BOOST_CHECK_THROW(run_output(mine.string()), orbvp::InputError);
    BOOST_CHECK_THROW(run_output(""), orbvp::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
