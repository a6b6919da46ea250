// tornado_<figure>.png: per headline figure, each assumption at the low and at the high end of
// its range with the rest at their values, the largest swing on top; the nominal value and the
// paper's as vertical lines. Drawn through GnuplotSession: only orbvp's own keys and numbers
// reach gnuplot.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace orbvp {

// The figures drawn, and their files' names in OUTDIR.
const std::vector<std::string>& tornado_figures();
std::string tornado_file(const std::string& figure);

// Draws them from uncertainty.json's contents into outdir (a figure without results is skipped).
void plot_tornados(const std::string& outdir, const nlohmann::json& study);

}  // namespace orbvp
