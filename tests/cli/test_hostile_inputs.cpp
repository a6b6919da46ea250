// Inputs that once hung orbvp, ate its memory or were silently accepted: a YAML alias bomb, deep
// nesting, a 27 MB scenario, a folder, a device, a FIFO or a socket where a file belongs, an
// unreadable file, duplicate keys in every kind of YAML file, a technology coefficient of 0 that
// divides, NaN, sweeps of millions of points. Each runs the real orbvp and must be refused:
// exit 2 within a second, a message naming the file (and the line and key where there is one),
// nothing simulated and no output written.
#define BOOST_TEST_MODULE test_hostile_inputs
#include "tlm/testing/sc_test_main.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::CliRun;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("hostile");
    return t;
}

std::string q(const std::string& p) { return "'" + p + "'"; }

std::string write(const std::string& name, const std::string& text) {
    const std::string p = tmp() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// A scenario of one bundled frame, then `extra`.
std::string scenario(const std::string& name, const std::string& extra = "") {
    return orbvp::test::tum_scenario(tmp(), name + ".yaml", name, 1, extra);
}

std::string fifo(const std::string& name) {
    const std::string p = tmp() / name;
    ::unlink(p.c_str());
    BOOST_TEST_REQUIRE(::mkfifo(p.c_str(), 0644) == 0);
    return p;
}

std::string socket_file(const std::string& name) {
    const std::string p = tmp() / name;
    ::unlink(p.c_str());
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    BOOST_TEST_REQUIRE(p.size() < sizeof a.sun_path);
    p.copy(a.sun_path, p.size());
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    BOOST_TEST_REQUIRE(::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0);
    ::close(fd);  // the socket file stays
    return p;
}

// The time a refusal may take: a second, five under AddressSanitizer (it slows every process).
constexpr double kLimitS = orbvp::test::kAddressSanitizer ? 5.0 : 1.0;

// `orbvp args` (which writes to `out`, if anything): exit 2 within kLimitS, every needle in the
// message, no simulation, and `out` never made.
void expect_refused(const std::string& what, const std::string& args, const std::string& out,
                    const std::vector<std::string>& needles, const std::string& prefix = "") {
    BOOST_TEST_CONTEXT(what) {
        const auto t0 = std::chrono::steady_clock::now();
        const CliRun r = orbvp::test::run_program(ORBVP_BIN, args, tmp(), "", prefix);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        BOOST_TEST(r.code == 2, "exit " << r.code << ": " << r.output());
        BOOST_TEST(s < kLimitS, s << " s");
        for (const auto& n : needles)
            BOOST_TEST(r.output().find(n) != std::string::npos, "'" << n << "' in: " << r.output());
        BOOST_TEST(r.output().find("simulated in") == std::string::npos);
        if (!out.empty()) BOOST_TEST(!fs::exists(out), out << " was written");
    }
}

void expect_run_refused(const std::string& what, const std::string& scenario_file, const std::string& args,
                        const std::vector<std::string>& needles, const std::string& prefix = "") {
    const std::string out = tmp() / ("out_" + what);
    expect_refused(what, "run " + q(scenario_file) + " -o " + q(out) + " " + args, out, needles, prefix);
}

// The classic "billion laughs": 594 bytes, 10^9 strings once its aliases are expanded.
std::string alias_bomb() {
    std::string y = "lol: &a [\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\"]\n";
    for (char c = 'b'; c <= 'i'; ++c) {
        y += std::string(1, c) + ": &" + c + " [";
        for (int i = 0; i < 9; ++i) y += std::string(i ? "," : "") + "*" + char(c - 1);
        y += "]\n";
    }
    return y;
}

std::string technology(const std::string& name, const std::string& pattern, const std::string& replacement) {
    return orbvp::test::technology_variant(tmp(), name, pattern, replacement);
}

int line_of(const std::string& file, const std::string& needle) {
    std::istringstream in(orbvp::test::slurp(file));
    int n = 1;
    for (std::string line; std::getline(in, line); ++n)
        if (line.find(needle) != std::string::npos) return n;
    return 0;
}

}  // namespace

BOOST_AUTO_TEST_CASE(yaml_aliases_nesting_and_size_are_bounded) {
    const std::string bomb = write("bomb.yaml", alias_bomb());
    BOOST_TEST(orbvp::test::slurp(bomb).size() < 600u);
    expect_run_refused("alias_bomb", bomb, "",
                       {bomb + ":1: 'lol': a YAML anchor (&name): aliases and anchors are not accepted"});
    // An alias needs an anchor before it: refused there.
    const std::string alias = write("alias.yaml", "name: &n a\ndescription: *n\nframes:\n  folder: x\n");
    expect_run_refused("alias", alias, "", {alias + ":1: 'name': a YAML anchor"});

    const std::string deep =
        write("deep.yaml", "name: deep\nparameters: " + std::string(10000, '[') + std::string(10000, ']') + "\n");
    expect_run_refused("deep_nesting", deep, "", {deep + ":2: 'parameters': nested deeper than 32 levels"});

    // 27 MB, 2 M keys; the unknown one on line 6 is never reached: the size is refused first.
    std::string big = "name: big\nframes:\n  folder: x\nparameters:\n  fast.threshold: 20\nunknown: 1\n";
    for (int i = 0; big.size() < 27u << 20; ++i) big += "k" + std::to_string(i) + ": 1\n";
    const std::string huge = write("huge.yaml", big);
    expect_run_refused("27_mb", huge, "", {huge + ": larger than 262144 bytes, the most a scenario file may have"});

    std::string keys = "name: keys\nparameters:\n";
    for (int i = 0; i < 2000; ++i) keys += "  k" + std::to_string(i) + ": 1\n";
    const std::string many = write("many_keys.yaml", keys);
    expect_run_refused("many_keys", many, "", {many + ":1003: 'parameters': more than 1000 keys in one mapping"});

    const std::string two = write("two_documents.yaml", "name: a\n---\nname: b\n");
    expect_run_refused("two_documents", two, "", {two + ":2: a second YAML document"});
}

BOOST_AUTO_TEST_CASE(only_regular_files_are_read) {
    const std::string folder = tmp() / "a_folder";
    fs::create_directories(folder);
    const std::string pipe = fifo("pipe.yaml"), sock = socket_file("sock.yaml");
    const std::string sc = scenario("plain");
    for (const auto& [name, path, kind] :
         {std::tuple{"folder", folder, "is a folder"}, std::tuple{"zero", std::string("/dev/zero"), "is a device"},
          std::tuple{"fifo", pipe, "is a FIFO"}, std::tuple{"socket", sock, "is a socket"}}) {
        const std::string n = name;
        expect_run_refused("scenario_" + n, path, "", {path + ": " + kind});
        expect_run_refused("params_" + n, sc, "--params " + q(path), {path + ": " + kind});
        expect_run_refused(
            "technology_" + n, sc, "--set power.technology=" + q(path),
            {"--set power.technology=" + path, "power.technology: technology file " + path + ": " + kind});
        expect_run_refused("pattern_" + n, sc, "--set descriptor.pattern=" + q(path),
                           {"descriptor.pattern: " + path + ": " + kind});
        const std::string files = write("files_" + n + ".yaml", "name: f\nframes:\n  files: [" + path + "]\n");
        expect_run_refused("frame_" + n, files, "", {files + ":3: frames.files: '" + path + "': " + kind});
        const std::string out = tmp() / ("sweep_" + n);
        expect_refused("sweep_" + n, "sweep " + q(path) + " -o " + q(out), out, {path + ": " + kind});
        const std::string cal = tmp() / ("cal_" + n);
        expect_refused("calibrate_" + n, "calibrate " + q(path) + " -o " + q(cal), cal, {path + ": " + kind});
        const std::string csv = tmp() / ("extract_" + n + ".csv");
        expect_refused("extract_" + n, "extract " + q(path) + " -o " + q(csv), csv, {path + ": " + kind});
    }
    // A sweep folder whose sweep.json is a FIFO, or no JSON: --collect reads nothing, or says so.
    const std::string sweep_dir = tmp() / "fifo_sweep";
    fs::create_directories(sweep_dir);
    fifo("fifo_sweep/sweep.json");
    expect_refused("collect_fifo", "sweep --collect " + q(sweep_dir), "",
                   {sweep_dir + ": not a sweep folder (sweep.json: is a FIFO)"});
    const std::string garbage_dir = tmp() / "garbage_sweep";
    fs::create_directories(garbage_dir);
    write("garbage_sweep/sweep.json", "{\"spec\": [");
    expect_refused("collect_garbage", "sweep --collect " + q(garbage_dir), "",
                   {garbage_dir + "/sweep.json: not a sweep plan"});
    // A report.json that is a FIFO: explain reads nothing and says what it is.
    const std::string run_dir = tmp() / "fifo_run";
    fs::create_directories(run_dir);
    const std::string report = fifo("fifo_run/report.json");
    expect_refused("explain_fifo", "explain " + q(run_dir), "", {report + ": is a FIFO"});
}

BOOST_AUTO_TEST_CASE(an_unreadable_file_is_named_with_the_reason) {
    const std::string sc = scenario("locked_scenario"),
                      params = write("locked_params.yaml", "parameters:\n  fast.threshold: 30\n");
    const std::string spec = write("locked_spec.yaml", "scenario: " + sc + "\ngrid:\n  fast.threshold: [20]\n");
    for (const auto& f : {sc, params, spec}) ::chmod(f.c_str(), 0);
    // root reads any file: as root, orbvp runs as nobody (who may enter the scratch folder).
    const std::string as = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
    if (!as.empty()) ::chmod(tmp().dir.c_str(), 0755);
    const std::string out = tmp() / "out_locked";
    expect_run_refused("unreadable_scenario", sc, "", {sc + ": cannot read (Permission denied)"}, as);
    const std::string other = scenario("readable");
    expect_run_refused("unreadable_params", other, "--params " + q(params),
                       {params + ": cannot read (Permission denied)"}, as);
    expect_refused("unreadable_spec", "sweep " + q(spec) + " -o " + q(out), out,
                   {spec + ": cannot read (Permission denied)"}, as);
}

BOOST_AUTO_TEST_CASE(duplicate_keys_are_refused_in_every_yaml_file) {
    const std::string sc = scenario("dup_base");
    const std::string params = write("dup_params.yaml", "parameters:\n  fast.threshold: 30\n  fast.threshold: 40\n");
    expect_run_refused("params_twice", sc, "--params " + q(params),
                       {params + ":3: 'parameters.fast.threshold': given twice (first at line 2)"});
    const std::string head = "scenario: " + sc + "\n";
    const std::string find =
        "find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, require: \"latency_ms <= 17\"}\n";
    for (const auto& [name, text, said] :
         {std::tuple{"find_twice", head + find + find, "spec_find_twice.yaml:3: 'find': given twice (first at line 2)"},
          std::tuple{"grid_entry_twice", head + "grid:\n  fast.threshold: [20]\n  fast.threshold: [30]\n",
                     "spec_grid_entry_twice.yaml:4: 'grid.fast.threshold': given twice (first at line 3)"},
          std::tuple{"scenario_twice", head + head + "grid:\n  fast.threshold: [20]\n",
                     "spec_scenario_twice.yaml:2: 'scenario': given twice (first at line 1)"}}) {
        const std::string spec = write(std::string("spec_") + name + ".yaml", text);
        const std::string out = tmp() / (std::string("out_") + name);
        expect_refused(name, "sweep " + q(spec) + " -o " + q(out), out, {said});
    }
    const std::string cal = write("cal_twice.yaml", head +
                                                        "fit:\n  clock.hz: {min: 100e6, max: 300e6}\n  clock.hz: {min: "
                                                        "100e6, max: 300e6}\n"
                                                        "measurements:\n  - name: a\n    latency_ms: 10\n");
    const std::string out = tmp() / "out_cal_twice";
    expect_refused("calibrate_fit_twice", "calibrate " + q(cal) + " -o " + q(out), out,
                   {cal + ":4: 'fit.clock.hz': given twice (first at line 3)"});
}

BOOST_AUTO_TEST_CASE(a_value_of_the_wrong_type_is_named_with_line_and_key) {
    const std::string head = "scenario: " + scenario("types_base") + "\n";
    const std::string find =
        "find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, require: \"latency_ms <= 17\"}\n";
    for (const auto& [name, text, said] :
         {std::tuple{"objective_mapping", head + "grid: {fast.threshold: [20]}\nobjectives: [{a: 1}]\n",
                     ":3: objectives: expected text"},
          std::tuple{"find_parameter_list", head + std::regex_replace(find, std::regex("clock.hz"), "[clock.hz]"),
                     ":2: find.parameter: expected text"},
          std::tuple{"find_require_mapping",
                     head + std::regex_replace(find, std::regex("\"latency_ms <= 17\""), "{a: 1}"),
                     ":2: find.require: expected text"}}) {
        const std::string spec = write(std::string("types_") + name + ".yaml", text);
        const std::string out = tmp() / (std::string("out_types_") + name);
        expect_refused(name, "sweep " + q(spec) + " -o " + q(out), out, {spec + said});
    }
}

BOOST_AUTO_TEST_CASE(technology_coefficients_are_checked_against_their_ranges) {
    const std::string sc = scenario("tech_base");
    const std::string zero = technology("dsp_zero.yaml", "max_width: \\{value: 27", "max_width: {value: 0");
    expect_run_refused("dsp_max_width_0", sc, "--set power.technology=" + q(zero),
                       {zero + ":" + std::to_string(line_of(zero, "max_width:")) +
                        ": key 'dsp.max_width': expected an integer in [1, 1024]"});
    const std::string nan = technology("nan.yaml", "static_w: \\{value: [0-9.]+", "static_w: {value: .nan");
    expect_run_refused("nan", sc, "--set power.technology=" + q(nan),
                       {nan + ":" + std::to_string(line_of(nan, "static_w:")) +
                        ": key 'device.static_w': expected a finite number, not .nan"});
    const std::string inf = technology("inf.yaml", "nominal_hz: \\{value: [0-9.e]+", "nominal_hz: {value: .inf");
    expect_run_refused("inf", sc, "--set power.technology=" + q(inf),
                       {"key 'cpu.krait.nominal_hz': expected a finite number"});
    const std::string lists = technology("lists.yaml", "depths: \\{value: \\[512, ", "depths: {value: [");
    expect_run_refused(
        "widths_and_depths", sc, "--set power.technology=" + q(lists),
        {lists + ":" + std::to_string(line_of(lists, "depths:")) + ": key 'm20k.depths': 5 depths for 6 widths"});
}

BOOST_AUTO_TEST_CASE(sweep_sizes_are_capped_on_the_product_before_anything_runs) {
    const std::string sc = scenario("sweep_base");
    const std::string head = "scenario: " + sc + "\n";
    for (const auto& [name, text, said] :
         {std::tuple{"product",
                     head + "grid:\n  fast.threshold: {from: 1, to: 160, step: 1}\n  features.max_per_level: {from: 1, "
                            "to: 160, step: 1}\n"
                            "random: {samples: 1000, ranges: {clock.hz: [100e6, 200e6]}}\n",
                     ":2: 25600000 points (1000 samples x 160 fast.threshold x 160 features.max_per_level); a sweep "
                     "runs at most 100000"},
          // Refused at its second axis, before a third could be expanded.
          std::tuple{"axes",
                     head + "grid:\n  features.max_per_level: {from: 1, to: 100000, step: 1}\n"
                            "  camera.vblank_lines: {from: 0, to: 9999, step: 1}\n  fast.threshold: {from: 0, to: 255, "
                            "step: 1}\n",
                     ":2: 1000000000 points (100000 features.max_per_level x 10000 camera.vblank_lines); a sweep runs "
                     "at most 100000"},
          std::tuple{"samples", head + "random: {samples: 1000000000, ranges: {clock.hz: [100e6, 200e6]}}\n",
                     ":2: random.samples: 1000000000 samples; a sweep runs at most 100000 points"},
          std::tuple{"axis", head + "grid:\n  clock.hz: {from: 1e6, to: 1e9, step: 1}\n",
                     ":3: grid.clock.hz: 999000001 values"},
          std::tuple{"out_of_range",
                     head + "grid:\n  fast.threshold: {from: 1, to: 100, step: 1}\n  clock.hz: [100e6, 5e12]\n",
                     ":4: grid.clock.hz: parameter 'clock.hz' = '5e12': expected a number in"},
          std::tuple{"range_outside", head + "random: {samples: 4, ranges: {fast.threshold: [1, 1e300]}}\n",
                     ":2: random.ranges.fast.threshold: [1, 1e+300] outside the parameter's range [0, 255]"}}) {
        const std::string spec = write(std::string("size_") + name + ".yaml", text);
        const std::string out = tmp() / (std::string("out_size_") + name);
        expect_refused(name, "sweep " + q(spec) + " -o " + q(out), out, {spec + said});
    }
}

BOOST_AUTO_TEST_CASE(messages_say_what_is_wrong) {
    // A NUL byte in the name is shown escaped, and the message goes on past it.
    const std::string nul = write("nul.yaml", "name: \"a\\0b\"\nframes:\n  folder: x\n");
    expect_run_refused("nul_in_name", nul, "", {nul + ":1: 'name' = 'a\\x00b': expected a plain name"});
    const CliRun r = orbvp::test::run_program(ORBVP_BIN, "frobnicate", tmp());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("orbvp: unknown command 'frobnicate' (expected one of: extract, run,") != std::string::npos,
               r.err);
    BOOST_TEST(r.err.find("sweep-task") == std::string::npos, r.err);
}

// The documented maximum frame with a timeout it cannot meet: refused before the simulation,
// with the timeout to raise, instead of a SOFT_RESET that cannot stop a frame mid-command.
BOOST_AUTO_TEST_CASE(a_frame_longer_than_the_driver_timeout_is_refused_before_simulating) {
    const std::string sc = scenario("max_frame", "  resize: 8192x8192\n");
    expect_run_refused("8192_frame", sc, "--set ddr.size_mb=256 --set frame.max_width=8192 --set frame.max_height=8192",
                       {"driver.irq_timeout_ms = 50: a frame of 8192x8192 takes at least 330.7 ms on the accelerator",
                        "raise driver.irq_timeout_ms (5x the frame, as its default is: 1654)"});
}
