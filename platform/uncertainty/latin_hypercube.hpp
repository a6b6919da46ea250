// A Latin hypercube of `samples` points in [0, 1)^dims: each dimension's range is cut into
// `samples` equal strata and every stratum holds exactly one point, so a few dozen samples cover
// each assumption's whole range (plain random draws leave gaps and clumps).
#pragma once
#include <cstdint>
#include <vector>

namespace orbvp {

// [sample][dimension]. Reproducible to the bit across compilers: mt19937_64's sequence is fixed
// by the standard, and the shuffle and the mapping to [0, 1) are ours (std::shuffle and the
// standard distributions are not specified exactly).
std::vector<std::vector<double>> latin_hypercube(std::size_t samples, std::size_t dims, std::uint64_t seed);

}  // namespace orbvp
