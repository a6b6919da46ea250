// `orbvp sweep --uncertainty N`: an uncertainty study at every point of a sweep, its runs made by
// the sweep's own backends (local -j, Slurm), so they resume as the sweep's points do. The studies
// are planned and summed up by platform/uncertainty, a room above this one: main hands run_sweep
// an implementation of this interface (dependency inversion, not an include upwards).
#pragma once
#include <string>
#include <vector>

#include "platform/sweep/sweep_results.hpp"
#include "platform/sweep/sweep_spec.hpp"

namespace orbvp {

class PointStudies {
public:
    virtual ~PointStudies() = default;
    // Plans the study of each of `points` (spec.uncertainty's samples and seed, the point's values
    // fixed, not sampled), writing nothing; ParamError for what it refuses.
    virtual void plan(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::string& outdir) = 0;
    // The top-level names of OUTDIR the studies write.
    virtual std::vector<std::string> outdir_names() const = 0;
    // The runs the planned studies need beyond the points themselves (each study's nominal run is
    // its point's), each once.
    virtual std::vector<SweepPoint> runs() const = 0;
    // Writes what the runs read besides the scenario (the technology file variants), once OUTDIR
    // is claimed and before they run.
    virtual void write_inputs() const = 0;
    // From the points' records and those of runs() (in its order), each point's study under
    // OUTDIR and its intervals into its record.
    virtual void finish(const std::vector<PointRecord>& runs, std::vector<PointRecord>& records) const = 0;
};

}  // namespace orbvp
