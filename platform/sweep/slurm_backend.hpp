// The Slurm backend of `orbvp sweep`: the points not yet done go to one job array (sbatch
// --array), each array task running a chunk of them one after the other as `orbvp run`
// processes into the same run folders as the local backend, so results are collected the same
// way. The job script's interpreter is orbvp itself (`#!/path/orbvp sweep-task`): no shell.
// What the job asks of the cluster (partition, time...) is SlurmOptions, on sbatch's argv.
#pragma once
#include <string>

#include "platform/sweep/slurm_options.hpp"
#include "platform/sweep/sweep_backend.hpp"

namespace orbvp {

class SlurmBackend : public SweepBackend {
public:
    SlurmBackend(std::string scenario, std::string outdir, int chunk, bool wait, std::vector<std::string> run_args = {},
                 SlurmOptions options = {})
        : scenario_(std::move(scenario)),
          outdir_(std::move(outdir)),
          chunk_(chunk),
          wait_(wait),
          run_args_(std::move(run_args)),
          options_(std::move(options)) {}
    // With wait: returns the records once the array has finished. Without: submits and returns
    // the records of the points already done (the others failed with "submitted").
    std::vector<PointRecord> evaluate(const std::vector<SweepPoint>& points) override;
    const std::string& job_id() const { return job_id_; }
    // The job files' names under OUTDIR/slurm: <batch_name><n>.json, .sbatch, _<task>.log. Two
    // backends of one OUTDIR (a sweep's points and their studies' runs) name theirs apart.
    std::string batch_name = "batch";

private:
    std::string scenario_, outdir_;
    int chunk_;
    bool wait_;
    std::vector<std::string> run_args_;  // as LocalBackend's
    SlurmOptions options_;
    int batches_ = 0;
    std::string job_id_;
};

// The records of `points` from their run folders (after a Slurm job, or for --collect): a point
// without a report is failed, with the last line of its log as the error.
std::vector<PointRecord> collect_points(const std::string& outdir, const std::vector<SweepPoint>& points,
                                        const std::vector<std::string>& figures = sweep_figures());

// `orbvp sweep-task SCRIPT BATCH.json`: one array task (SLURM_ARRAY_TASK_ID) runs its chunk,
// SLURM_CPUS_PER_TASK points at once.
int run_sweep_task(const std::string& batch_file);

}  // namespace orbvp
