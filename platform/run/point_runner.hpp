// One design point = one `orbvp run` process (SystemC elaborates once per process): the
// scenario, its --set list, a run folder; the figures come back from the run's report.json,
// never from its printed lines. Used by `orbvp sweep` and `orbvp calibrate`.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/run/output_set.hpp"

namespace orbvp {

struct PointRequest {
    std::string scenario;               // scenario file
    std::vector<std::string> sets;      // "key=value", passed as --set
    std::string run_dir;                // the run's OUTDIR; its log goes to run_dir + ".log"
    std::string executable;             // orbvp to start; empty = this program (/proc/self/exe)
    std::vector<std::string> run_args;  // more arguments of `orbvp run` (point_run_args)
};

// The arguments of a point's `orbvp run` beyond its scenario and sets: what it writes, and the
// folder of decoded frames the points of one study share (FrameCache), so each frame file is
// decoded once per study rather than once per point.
std::vector<std::string> point_run_args(const OutputSet& outputs, const std::string& frame_cache);

struct PointResult {
    bool ok = false;
    int exit_code = -1;     // of the child; 2 = it refused its input
    std::string error;      // the child's last error line, when !ok
    nlohmann::json report;  // the parsed report.json, when ok
    double wall_s = 0;      // whole-process wall time
};

PointResult run_point(const PointRequest& p);

// The largest report.json read: a run of a million frames writes about 200 MB.
constexpr std::uintmax_t kMaxReportBytes = 1ull << 30;

// The report.json of a finished run folder, or null when there is none (or it does not parse).
nlohmann::json read_run_report(const std::string& run_dir);
// The last non-empty line of a child's log file: its error message ("" when there is none).
std::string last_line(const std::string& file);

}  // namespace orbvp
