// A sweep spec (YAML) and the design points it names. Format:
//   scenario: ../scenarios/default.yaml     # relative to the spec file
//   set: {camera.fps: 60}                   # optional: fixed for every point
//   grid:                                   # cartesian product, first key outermost
//     clock.hz: [100e6, 150e6, 203e6]
//     fast.threshold: {from: 10, to: 40, step: 10}
//   random: {samples: 50, seed: 1, ranges: {ddr.t_cl_ns: [10, 200]}}
//                                           # each sample crossed with the grid
//   objectives: [latency_ms, energy_per_frame_mj, aluts]   # Pareto front
//   outputs: [report]                       # what each point writes (orbvp run --outputs);
//                                           # default report: report.json and trace.csv only
//   slurm: {partition: batch, time: "0:30:00"}   # optional: --backend slurm's requests
//   uncertainty: {samples: 16, seed: 1}     # optional: an uncertainty study at each point
//                                           # (orbvp sweep --uncertainty N), not with find:
// or, instead of grid/random, a deadline question answered by bisection:
//   find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6,
//          require: "skipped_frames == 0 and latency_ms <= 16.7"}
// Every key, value and point is checked against the platform's parameters before anything runs;
// errors name the spec file, the line and the key.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "platform/host/fnv1a.hpp"
#include "platform/run/output_set.hpp"
#include "platform/sweep/require_expr.hpp"
#include "platform/sweep/slurm_options.hpp"
#include "tlm/config/param_set.hpp"

namespace orbvp {

// The most points a sweep may name, grid and random samples crossed: checked on the spec,
// before a point is made (each is a simulation).
constexpr long kMaxSweepPoints = 100000;

// The figures every point yields (results.csv's columns); objectives and `require` may name any
// other number of report.json too (platform/report/report_figures.hpp).
const std::vector<std::string>& sweep_figures();
bool figure_is_maximized(const std::string& figure);  // throughput, sustained rate, features

struct FindSpec {
    std::string parameter;
    double min = 0, max = 0, tolerance = 0;
    bool integer = false;  // an integer parameter: bisection on whole numbers
    RequireExpr require;
};

// Each point's uncertainty study (`uncertainty:` or --uncertainty N): `samples` Latin hypercube
// samples of the scenario's ranged parameters with the point's values fixed; none when 0.
struct UncertaintySpec {
    int samples = 0;
    std::uint64_t seed = 1;
    bool on() const { return samples > 0; }
};
constexpr int kMinUncertaintySamples = 2;

struct SweepPoint {
    std::vector<std::pair<std::string, std::string>> values;  // the varied keys, canonical text
    std::string hash;                                         // 16 hex digits: scenario + every --set
    std::vector<std::string> sets() const;                    // fixed + varied, as key=value
    std::vector<std::string> fixed;                           // the spec's `set`, canonical
};

struct SweepSpec {
    std::string path;      // the spec file
    std::string scenario;  // resolved scenario path
    std::vector<std::pair<std::string, std::string>> fixed;
    std::vector<std::pair<std::string, std::vector<std::string>>> grid;
    int samples = 0;
    std::uint64_t seed = 0;
    std::vector<std::pair<std::string, std::pair<double, double>>> ranges;
    std::vector<std::string> objectives;
    OutputSet outputs = OutputSet::report_only();  // each point's (OutputSet::parse of `outputs:`)
    std::optional<FindSpec> find;
    SlurmOptions slurm;
    UncertaintySpec uncertainty;

    std::vector<std::string> varied_keys() const;  // results.csv's parameter columns, in order
    // results.csv's figure columns: sweep_figures(), then the other figures the objectives and
    // `require` name.
    std::vector<std::string> figures() const;
    std::vector<SweepPoint> points() const;  // grid x random, in a fixed order
    // The point for `values` (checked against the scenario's parameters; ParamError if refused).
    SweepPoint point(std::vector<std::pair<std::string, std::string>> values) const;
};

// Throws ParamError "file:line: key: what was expected".
SweepSpec load_sweep_spec(const std::string& path);

}  // namespace orbvp
