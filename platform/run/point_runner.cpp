#include "platform/run/point_runner.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "platform/host/child_process.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;
std::string last_line(const std::string& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

nlohmann::json read_run_report(const std::string& run_dir) {
    try {
        return nlohmann::json::parse(
            read_input_file((fs::path(run_dir) / "report.json").string(), "file", kMaxReportBytes));
    } catch (const FileError&) {
        return nullptr;
    } catch (const nlohmann::json::exception&) {
        return nullptr;
    }
}

std::vector<std::string> point_run_args(const OutputSet& outputs, const std::string& frame_cache) {
    return {"--outputs", outputs.text(), "--frame-cache", fs::absolute(frame_cache).string()};
}

PointResult run_point(const PointRequest& p) {
    std::vector<std::string> argv{p.executable.empty() ? self_executable() : p.executable, "run", p.scenario, "-o",
                                  p.run_dir};
    for (const auto& s : p.sets) {
        argv.push_back("--set");
        argv.push_back(s);
    }
    argv.insert(argv.end(), p.run_args.begin(), p.run_args.end());
    const std::string log = p.run_dir + ".log";
    std::error_code ec;
    const fs::path parent = fs::path(p.run_dir).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
    const auto t0 = std::chrono::steady_clock::now();
    const ChildExit e = run_child(argv, log, log);
    PointResult r;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.exit_code = e.code;
    if (!e.error.empty()) {
        r.error = e.error;
        return r;
    }
    if (e.code != 0) {
        r.error = last_line(log);
        if (r.error.empty()) r.error = "orbvp run exited with " + std::to_string(e.code);
        return r;
    }
    r.report = read_run_report(p.run_dir);
    if (r.report.is_null()) {
        r.error = p.run_dir + "/report.json: missing or unreadable after a successful run";
        return r;
    }
    r.ok = true;
    return r;
}

}  // namespace orbvp
