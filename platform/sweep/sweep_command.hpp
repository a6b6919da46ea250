// `orbvp sweep` and the interpreter of its Slurm array tasks.
#pragma once
#include <string>
#include <vector>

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
};
int run_sweep(SweepOptions o);
int run_sweep_task(const std::string& batch_file);  // inside a Slurm array task

}  // namespace orbvp
