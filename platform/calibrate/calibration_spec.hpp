// A calibration spec (YAML) for `orbvp calibrate`:
//   scenario: ../default.yaml                  # relative to the spec file
//   fit:                                       # parameters to fit: bounds, optional start
//     pipeline.pixels_per_clock: {min: 0.05, max: 4}
//     ddr.read_latency_cycles: {min: 0, max: 1000, start: 20}
//     fast.threshold: range                    # its plausible range (what orbvp uncertainty samples)
//   measurements:                              # each: overrides + any measured figures
//     - name: t10-150MHz
//       set: {fast.threshold: 10, clock.hz: 150e6}
//       latency_ms: 12.3                       # a key of report.json's summary, or a path
//       resources.blocks.orientation.aluts: 848   # into report.json's resources
//       check: {energy_per_frame_mj: 40}       # optional: compared and reported, not fitted
//   max_condition: 1000                        # optional: the identifiability bound
// Every error names the file, the line and the key, before anything runs.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace orbvp {

struct FitParameter {
    std::string key;
    double min = 0, max = 0, start = 0;
    bool integer = false;
    int line = 0;
};

struct MeasuredFigure {
    std::string key;  // summary key, or "resources.…" path
    double value = 0;
    int line = 0;
    bool check = false;  // reported against the prediction, not part of the fit
};

struct Measurement {
    std::string name;
    std::vector<std::string> sets;  // key=value
    std::vector<MeasuredFigure> figures;
    int line = 0;
};

struct CalibrationSpec {
    std::string path, scenario;
    std::vector<FitParameter> fit;
    std::vector<Measurement> measurements;
    double max_condition = 1e3;
};

CalibrationSpec load_calibration_spec(const std::string& path);

// The report figures a measurement may name: every numeric key of report.json's summary.
const std::vector<std::string>& summary_figures();

}  // namespace orbvp
