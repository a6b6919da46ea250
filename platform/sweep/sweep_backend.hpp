// Where a sweep's points run. The local backend keeps -j `orbvp run` processes going on this
// machine; the Slurm backend (slurm_backend.hpp) hands them to sbatch as one job array. Either
// way a point is done when its run folder holds a report.json, so a re-run skips it.
#pragma once
#include <string>
#include <vector>

#include "platform/sweep/sweep_results.hpp"

namespace orbvp {

class SweepBackend {
public:
    virtual ~SweepBackend() = default;
    // Runs the points not yet done (their run folders under outdir) and returns one record per
    // point, in order. Returns only once all have finished.
    virtual std::vector<PointRecord> evaluate(const std::vector<SweepPoint>& points) = 0;
    std::vector<std::string> figures = sweep_figures();  // read from each report (SweepSpec::figures())
};

class LocalBackend : public SweepBackend {
public:
    // `run_args`: given to every point's `orbvp run` (PointRequest::run_args).
    LocalBackend(std::string scenario, std::string outdir, unsigned jobs, std::vector<std::string> run_args = {})
        : scenario_(std::move(scenario)), outdir_(std::move(outdir)), jobs_(jobs), run_args_(std::move(run_args)) {}
    std::vector<PointRecord> evaluate(const std::vector<SweepPoint>& points) override;

private:
    std::string scenario_, outdir_;
    unsigned jobs_;
    std::vector<std::string> run_args_;
};

// A record for a point that ran earlier (its report.json is there, with `figures`) or false when
// it did not.
bool reuse_done_point(const std::string& outdir, const SweepPoint& p, PointRecord& r,
                      const std::vector<std::string>& figures = sweep_figures());

}  // namespace orbvp
