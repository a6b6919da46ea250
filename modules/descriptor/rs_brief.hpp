// RS-BRIEF: a rotationally symmetric test pattern, so that steering is a rotation of the
// unsteered descriptor's bits. The 256 pairs are 8 base pairs each turned by the 32 angles
// k * 2 pi / 32 (pair g * 32 + k is base pair g turned by k steps, rounded to pixels). A
// feature's angle is quantized to the nearest of the 32 (its bin m); turning the pattern by m
// steps maps pair (g, k) onto pair (g, k + m), so the steered bit (g, k) is the unsteered bit
// (g, (k + m) mod 32): each 32-bit group rotated right by m. The tests read fixed pixels.
#pragma once
#include <cstdint>

#include "modules/common/feature.hpp"
#include "modules/descriptor/brief_pattern.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"

namespace orbvp {

constexpr int kRsBriefAngles = 32;
constexpr int kRsBriefGroups = kDescriptorBits / kRsBriefAngles;  // 8 base pairs
// tan(5.625), tan(16.875), tan(28.125), tan(39.375) degrees in Q16: the boundaries between the
// bins at 0, 11.25, 22.5, 33.75 and 45 degrees.
constexpr std::int64_t kRsBriefTanQ16[] = {6455, 19880, 35030, 53784};

// The base pairs are the first 8 of gaussian_pattern(seed, Disc) with both points within 14
// pixels of the centre (turned and rounded they stay within 15: the paper's 31-line LB3) and 2
// or more pixels apart; each turned by x' = x cos - y sin, y' = x sin + y cos (Steer's sense),
// rounded half away from zero.
BriefPattern rs_brief_pattern(std::uint32_t seed = kDefaultPatternSeed);

// The bin of atan2(sin, cos) among the 32 angles, the nearest, in 0..31: an octant from the
// signs and |sin| > |cos|, then four compares of |sin| against |cos| tan((j + 1/2) 2 pi / 32)
// in Q16 within it. Integer arithmetic only.
int angle_bin(const SinCos& sc);

// The steered descriptor from the unsteered one: each 32-bit group (bytes 4g..4g+3, little
// endian) rotated right by `bin`.
Descriptor steer_bits(const Descriptor& unsteered, int bin);

// The pattern's points unturned, as describe() takes them.
RotatedPattern fixed_points(const BriefPattern& p);

}  // namespace orbvp
