// A Latin hypercube of `samples` points in [0, 1)^dims: each dimension's range is cut into
// `samples` equal strata and every stratum holds exactly one point, so a few dozen samples cover
// each assumption's whole range (plain random draws leave gaps and clumps).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace orbvp {

// [sample][dimension], one dimension per name. Each dimension's column is drawn from a stream
// of its own, seeded by the seed and its name alone: the same assumption gets the same column in
// every study of the same seed and size whatever else is sampled, so two studies (an accelerator
// and a CPU on the same DDR) pair their samples on the assumptions they share. Reproducible to
// the bit across compilers: mt19937_64 and seed_seq are fixed by the standard, and the shuffle
// and the mapping to [0, 1) are ours (std::shuffle and the distributions are not specified exactly).
std::vector<std::vector<double>> latin_hypercube(std::size_t samples, const std::vector<std::string>& names,
                                                 std::uint64_t seed);

}  // namespace orbvp
