// The 256 point pairs of steered BRIEF, as offsets in the 31x31 patch.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace orbvp {

constexpr int kDescriptorBits = 256;

struct PointPair {
    int x1, y1, x2, y2;
};

using BriefPattern = std::vector<PointPair>;

// Seed of the default pattern: fixed so that every build, run and RTL testbench uses one table.
constexpr std::uint32_t kDefaultPatternSeed = 0x4F524256;  // "ORBV"

// Where the default pattern's points may lie (parameter `descriptor.pattern_region`).
enum class PatternRegion {
    Square,  // the 31x31 patch: rotated points reach up to 15*sqrt(2), so LB3/RB3 need up to 45 lines (43 for the built-in pattern)
    Disc,  // the radius-15 circular patch: rotated points stay in the paper's 31-line LB3/RB3
};

// The paper's pattern: each coordinate drawn from an isotropic Gaussian with sigma = 31/5
// (BRIEF's "G II" rule, sigma^2 = S^2/25), rounded to the nearest pixel, redrawn when outside
// the region. mt19937 + Box-Muller written out here, so the table does not depend on a
// standard library's distribution implementation.
BriefPattern gaussian_pattern(std::uint32_t seed = kDefaultPatternSeed, PatternRegion region = PatternRegion::Square);

// "x1 y1 x2 y2" per line, 256 lines, '#' comments and blank lines allowed, |coordinate| <= 15.
// Throws std::runtime_error naming the file and line on any deviation.
BriefPattern load_pattern(const std::string& path);

// Largest distance from the centre of any pattern point: rotated points stay within it.
double pattern_radius(const BriefPattern& p);

}  // namespace orbvp
