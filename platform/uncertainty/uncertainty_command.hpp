// `orbvp uncertainty SCENARIO -o OUTDIR [-n SAMPLES] [-j N] [--seed S] [--set k=v ...]
// [--against OTHER]`: samples the scenario's
// assumptions (its ranged parameters) over their ranges, runs each sample as an `orbvp run`
// through the sweep's runners (local, or Slurm with --backend slurm [--chunk K]), and writes uncertainty.json, uncertainty.md and
// tornado_<figure>.png. OUTDIR is guarded as a sweep's (marker written_by "orbvp uncertainty");
// its runs/ are reused by a re-run, so an interrupted study resumes. With --against OTHER, OTHER
// gets the same study under OUTDIR/against/ (the same seed and size: each assumption the two share
// takes the same value in both, sample by sample), and uncertainty.json compares them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace orbvp {

struct UncertaintyOptions {
    std::string scenario, outdir;
    int samples = 64;
    int jobs = 0;                   // 0 = the machine's cores
    std::string backend = "local";  // or slurm: one sbatch job array per study, as `orbvp sweep`'s
    int chunk = 1;                  // slurm: points per array task
    std::uint64_t seed = 1;
    std::vector<std::string> sets;  // --set key=value: in every point, and fixed (not sampled)
    std::string against;            // a second scenario studied beside it, sample by sample (OUTDIR/against)
};
int run_uncertainty(const UncertaintyOptions& o);

}  // namespace orbvp
