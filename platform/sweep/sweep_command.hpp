// `orbvp sweep` and the interpreter of its Slurm array tasks.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "platform/sweep/point_studies.hpp"
#include "platform/sweep/slurm_options.hpp"

namespace orbvp {

struct SweepOptions {
    std::string spec, outdir;
    int jobs = 0;                   // 0 = the machine's cores
    std::string backend = "local";  // local | slurm
    int chunk = 1;                  // slurm: points per array task
    bool wait = true;               // slurm: false = submit, then `--collect`
    std::string collect;            // OUTDIR of a submitted sweep to gather
    SlurmOptions slurm;             // slurm: over the spec's slurm: section
    int uncertainty = 0;            // --uncertainty N: each point's study (over the spec's uncertainty:)
    std::optional<std::uint64_t> uncertainty_seed;  // --uncertainty-seed S
};
// `studies`: what --uncertainty (or the spec's uncertainty:) runs at each point; a sweep that asks
// for them without is refused.
int run_sweep(SweepOptions o, PointStudies* studies = nullptr);
int run_sweep_task(const std::string& batch_file);  // inside a Slurm array task

}  // namespace orbvp
