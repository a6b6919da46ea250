// histogram_<figure>.png for the latency and the energy: how the samples of a study spread (the
// interval says where 90 % of them lie, the histogram whether they cluster, skew or split, as the
// latency does when descriptor.tests_per_cycle reaches 1), with the nominal value, the 5 % and
// 95 % points and the paper's value as vertical lines. Drawn through GnuplotSession.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace orbvp {

// The figures drawn, and their files' names in OUTDIR.
const std::vector<std::string>& histogram_figures();
std::string histogram_file(const std::string& figure);

// `samples`: per figure its samples' values (a figure without any is skipped); `study`:
// uncertainty.json's contents, for the lines.
void plot_histograms(const std::string& outdir, const nlohmann::json& study,
                     const std::map<std::string, std::vector<double>>& samples);

}  // namespace orbvp
