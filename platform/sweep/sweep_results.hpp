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

// A figure's 5 %, 50 % and 95 % points over a point's uncertainty study (sweep --uncertainty).
struct FigureInterval {
    double p5 = 0, p50 = 0, p95 = 0;
};

struct PointRecord {
    SweepPoint point;
    PointResult result;
    bool reused = false;                    // its run folder was there from an earlier sweep
    std::map<std::string, double> figures;  // SweepSpec::figures(), when completed()
    // Frames the run completed (status ok). With none (every frame timed out, say) the per-frame
    // figures are averages over nothing: such a point is failed, has no figures, meets no
    // requirement and is on no front.
    int completed_frames = 0;
    std::string no_frame;  // why, when the run succeeded but completed no frame
    bool completed() const { return result.ok && completed_frames > 0; }
    const char* status() const { return completed() ? "ok" : "failed"; }
    const std::string& error() const { return result.ok ? no_frame : result.error; }
    bool pareto = false;
    std::string run_dir;  // relative to the sweep's OUTDIR
    // With --uncertainty: per figure of SweepSpec::figures(), when the study had samples; and
    // the study's folder relative to OUTDIR.
    std::map<std::string, FigureInterval> intervals;
    std::string study_dir;
};

// The run folder of a point inside OUTDIR.
std::string point_run_dir(const std::string& outdir, const SweepPoint& p);

// Fills record.figures (`names`: report_figures.hpp) and completed_frames from
// record.result.report; a report without one of the figures is a failure.
void read_figures(PointRecord& r, const std::vector<std::string>& names = sweep_figures());

// Marks the non-dominated ok points (each objective minimized, or maximized, figure_is_maximized).
void mark_pareto(std::vector<PointRecord>& records, const std::vector<std::string>& objectives);

// results.csv: varied parameters, spec.figures(), pareto, status, run_dir and, with
// --uncertainty, <figure>_p5, <figure>_p50, <figure>_p95 per figure. Deterministic (no wall time).
std::string results_csv(const SweepSpec& spec, const std::vector<PointRecord>& records);
nlohmann::json results_json(const SweepSpec& spec, const std::vector<PointRecord>& records);

// Writes results.csv and results.json into outdir, each whole or not at all.
void write_results(const std::string& outdir, const SweepSpec& spec, const std::vector<PointRecord>& records);

}  // namespace orbvp
