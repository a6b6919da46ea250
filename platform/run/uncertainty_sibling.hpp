// Where an `orbvp uncertainty` study of the same configuration lies beside a run, for `orbvp
// run`'s summary line. Found among OUTDIR's siblings (the folders beside it, as `out/fang` and
// `out/unc` lie side by side), because a run writes nothing outside OUTDIR and reads no index:
// a sibling is such a study when its marker says written_by "orbvp uncertainty" and its
// scenario.yaml (the study's copy of the scenario it sampled) has the same text as the run's
// scenario file, with the same --set list and no --params (a study has none). The text, not the
// path: a scenario edited since the study no longer matches.
#pragma once
#include <string>
#include <vector>

namespace orbvp {

// " (uncertainty study of this scenario: DIR, latency 8.36-10.69 ms, energy ... mJ a frame,
// 5-95 %)" or "" when there is none; at most kMaxSiblings entries of OUTDIR's parent are looked at.
std::string uncertainty_sibling_note(const std::string& outdir, const std::string& scenario,
                                     const std::vector<std::string>& sets, const std::vector<std::string>& params);

}  // namespace orbvp
