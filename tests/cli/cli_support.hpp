// Running the orbvp program as a user does, for the command-line tests of every folder: a scratch
// folder per test process, the exit code and what the program printed.
#pragma once
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace orbvp::test {

// True in the AddressSanitizer build (.ci/sanitize): its quarantine keeps freed memory resident
// by design, so peak-RSS bounds do not hold there and the memory tests skip them.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// A folder of its own under the system's temporary folder, removed when the process ends.
struct ScratchDir {
    std::filesystem::path dir;
    explicit ScratchDir(const std::string& tag)
        : dir(std::filesystem::temp_directory_path() / ("orbvp_" + tag + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    ~ScratchDir() { std::filesystem::remove_all(dir); }
    std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

// report.json's summary keys that measure the host (wall times), not the platform: what two
// runs of the same scenario may differ in.
inline const std::vector<const char*>& host_timing_keys() {
    static const std::vector<const char*> keys = {"simulation_wall_s", "simulation_ms_per_frame",
                                                  "frame_decode_ms_per_frame", "frame_decode_wait_ms_per_frame",
                                                  "output_write_ms_per_frame"};
    return keys;
}

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

struct CliRun {
    int code = -1;
    std::string out, err;
    std::string output() const { return out + err; }
};

// `program args`, with stdout and stderr captured in files of `scratch`; run in folder `cwd` if
// given, under the command `wrapper` if given (e.g. "setpriv --reuid=65534 ").
inline CliRun run_program(const std::string& program, const std::string& args, const ScratchDir& scratch,
                          const std::string& cwd = "", const std::string& wrapper = "") {
    const std::string out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    const std::string cd = cwd.empty() ? "" : "cd '" + cwd + "' && ";
    const int st =
        std::system((cd + wrapper + "'" + program + "' " + args + " >'" + out + "' 2>'" + err + "'").c_str());
    CliRun r;
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

// A suite of one orbvp command: the scratch folder its cases share and the command run there
// with a case's arguments (`sweep("spec.yaml -o out")`).
struct CommandSuite {
    std::string program, command;
    ScratchDir scratch;
    CommandSuite(std::string program_path, std::string name, const std::string& tag)
        : program(std::move(program_path)), command(std::move(name)), scratch(tag) {}
    CliRun operator()(const std::string& args) const { return run_program(program, command + " " + args, scratch); }
};

// A scenario file `file` in `scratch`: the first `count` bundled TUM fr3 office frames (the
// default scenario's sequence) under `name`, then `extra` YAML (e.g. "parameters:\n  ...").
inline std::string tum_scenario(const ScratchDir& scratch, const std::string& file, const std::string& name, int count,
                                const std::string& extra = "") {
    const std::string p = scratch / file;
    std::ofstream(p) << "name: " << name
                     << "\nframes:\n  folder: " << std::filesystem::absolute("scenarios/frames/tum_fr3_office").string()
                     << "\n  count: " << count << "\n"
                     << extra;
    return p;
}

// The bundled technology file with the first match of `pattern` replaced, written to `file` in
// `scratch`; the path. Throws when nothing matched (the test would check the bundled file).
inline std::string technology_variant(const ScratchDir& scratch, const std::string& file, const std::string& pattern,
                                      const std::string& replacement) {
    const std::string text = slurp("scenarios/tech/stratix_v.yaml");
    const std::string changed =
        std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
    if (changed == text) throw std::logic_error("technology_variant: '" + pattern + "' is not in the bundled file");
    const std::string p = scratch / file;
    std::ofstream(p, std::ios::binary) << changed;
    return p;
}

// The i-th frame of the bundled TUM sequence (scenarios/frames/tum_fr3_office, by name), as an
// absolute path; the tests run from the repository's root.
inline std::string bundled_frame(std::size_t i) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator("scenarios/frames/tum_fr3_office"))
        names.push_back(std::filesystem::absolute(e.path()).string());
    std::sort(names.begin(), names.end());
    return names.at(i);
}

}  // namespace orbvp::test
