// `orbvp uncertainty SCENARIO -o OUTDIR [-n SAMPLES] [-j N] [--seed S]`: samples the scenario's
// assumptions (its ranged parameters) over their ranges, runs each sample as an `orbvp run`
// through the sweep's local runners, and writes uncertainty.json, uncertainty.md and
// tornado_<figure>.png. OUTDIR is guarded as a sweep's (marker written_by "orbvp uncertainty");
// its runs/ are reused by a re-run, so an interrupted study resumes.
#pragma once
#include <cstdint>
#include <string>

namespace orbvp {

struct UncertaintyOptions {
    std::string scenario, outdir;
    int samples = 64;
    int jobs = 0;  // 0 = the machine's cores
    std::uint64_t seed = 1;
};
int run_uncertainty(const UncertaintyOptions& o);

}  // namespace orbvp
