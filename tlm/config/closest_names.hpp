// "Did you mean" for a misspelt name (a parameter key, a subcommand, a report figure): the
// candidates a few edits away, nearest first.
#pragma once
#include <string>
#include <vector>

namespace orbvp {

// At most `max` candidates within an edit distance (insertions, deletions, substitutions and
// swaps of neighbours) of a quarter of the name's length (at least 2), or whose last dotted part
// is the name (a bare "threshold" finds the key ending in ".threshold"); nearest first, ties in
// the candidates' order.
std::vector<std::string> closest_names(const std::string& name, const std::vector<std::string>& candidates,
                                       std::size_t max = 3);

// " (did you mean 'a' or 'b'?)", or "" when nothing is close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace orbvp
