// What a sweep found: one record per point, its figures read from the run's report.json, the
// Pareto front over the objectives, and results.csv / results.json.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/run/point_runner.hpp"
#include "platform/sweep/sweep_spec.hpp"

namespace orbvp {

struct PointRecord {
    SweepPoint point;
    PointResult result;
    bool reused = false;                    // its run folder was there from an earlier sweep
    std::map<std::string, double> figures;  // sweep_figures(), when result.ok
    // Frames the run completed (status ok). With none (every frame timed out, say) the per-frame
    // figures are averages over nothing: such a point meets no requirement and is on no front.
    int completed_frames = 0;
    bool completed() const { return result.ok && completed_frames > 0; }
    bool pareto = false;
    std::string run_dir;  // relative to the sweep's OUTDIR
};

// The run folder of a point inside OUTDIR.
std::string point_run_dir(const std::string& outdir, const SweepPoint& p);

// Fills record.figures from record.result.report; a report without one of them is a failure.
void read_figures(PointRecord& r);

// Marks the non-dominated ok points (each objective minimized, or maximized, figure_is_maximized).
void mark_pareto(std::vector<PointRecord>& records, const std::vector<std::string>& objectives);

// results.csv: varied parameters, figures, pareto, status, run_dir. Deterministic (no wall time).
std::string results_csv(const SweepSpec& spec, const std::vector<PointRecord>& records);
nlohmann::json results_json(const SweepSpec& spec, const std::vector<PointRecord>& records);

// Writes results.csv and results.json into outdir, each whole or not at all.
void write_results(const std::string& outdir, const SweepSpec& spec, const std::vector<PointRecord>& records);

}  // namespace orbvp
