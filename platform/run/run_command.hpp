// `orbvp run` and its flow for any ARM task on cpu0 (TaskContext: scenario_run.hpp).
#pragma once
#include <string>
#include <vector>

#include "platform/run/scenario_run.hpp"

namespace orbvp {

struct RunOptions {
    std::string scenario, outdir;
    std::vector<std::string> sets;
    std::vector<std::string> params;   // parameter files, applied after the scenario and before sets
    std::vector<std::string> outputs;  // --outputs words (OutputSet::parse); none: every output
    std::string frame_cache;           // --frame-cache: a FrameCache's folder ("" none)
};
int run_platform(const RunOptions& o);

// Loads and checks the scenario, simulates the SoC with `task` on cpu0, writes OUTDIR; returns
// the exit code (0 done, 2 bad input, 1 failure) after printing errors prefixed by `program`.
int run_scenario(const RunOptions& options, const ArmTask& task, const std::string& program = "orbvp run");

}  // namespace orbvp
