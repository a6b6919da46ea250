// A sweep's OUTDIR gets the protection of a run's (see atomic_output.hpp): orbvp writes only
// into a new or empty folder or one an earlier sweep wrote, whose marker (.orbvp-output,
// {"written_by": "orbvp sweep", "files": [...]}) lists every top-level name there. Below
// runs/ each point's folder is an `orbvp run` OUTDIR with its own marker, beside its .log.
// Anything else (a file the user added, a run folder without its marker, another tool's
// folder) is refused before anything runs, and the sweep reuses its own earlier points.
#pragma once
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "platform/sweep/sweep_spec.hpp"

namespace orbvp {

class OutputLock;

// Checks `outdir` (InputError naming what is foreign) and, when `write` is set, takes its lock
// (held while the returned lock lives: a second sweep into it is refused), creates it and
// writes the marker with the names this sweep may write (so a sweep killed half-way leaves a
// folder its next run accepts). `--collect` checks without writing (and returns no lock).
// `extra`: the names the sweep's point studies write (PointStudies::outdir_names).
std::unique_ptr<OutputLock> claim_sweep_outdir(const std::string& outdir, const SweepSpec& spec, bool write,
                                               const std::vector<std::string>& extra = {});

// The same for another command whose points run under OUTDIR/runs (`orbvp uncertainty`): the
// marker's written_by, the file only that command writes, and the top-level names it may write.
struct PointsOutdir {
    std::string written_by, signature;
    std::set<std::string> names;
};
std::unique_ptr<OutputLock> claim_points_outdir(const std::string& outdir, const PointsOutdir& kind, bool write);

}  // namespace orbvp
