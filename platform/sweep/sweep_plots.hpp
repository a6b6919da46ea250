// A sweep's pictures (gnuplot, started without a shell): pareto.png, the first two objectives
// with the front marked, and one <parameter>.png per varied parameter, a panel per objective.
#pragma once
#include <string>
#include <vector>

#include "platform/sweep/sweep_results.hpp"

namespace orbvp {

// Writes OUTDIR/plots/*.dat + *.gp and the PNGs beside results.csv. Throws std::runtime_error
// when gnuplot fails (the results are already written by then).
void plot_sweep(const std::string& outdir, const SweepSpec& spec, const std::vector<PointRecord>& records);

}  // namespace orbvp
