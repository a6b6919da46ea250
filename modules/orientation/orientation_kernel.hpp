// Orientation module data path: the paper's word-length truncation of (m10, m01) to N bits, then
// sin = m01 / sqrt(m10^2 + m01^2), cos = m10 / sqrt(...) with 2 multipliers, 1 square root and
// 2 dividers, all integer. Output: signed fixed point with `frac_bits` fraction bits (Q1.F), the
// format RAM2 stores (Q1.14 in 16 bits by default).
#pragma once
#include <cstdint>

namespace orbvp {

template <class T>
class ParamTable;

// orientation.word_length: N of the paper (section IV.A), 20 keeps every bit of the 21-bit moments;
// orientation.frac_bits: fraction bits of sin/cos.
struct OrientationConfig {
    int word_length, frac_bits;
    OrientationConfig();
    OrientationConfig(int word_length, int frac_bits) : word_length(word_length), frac_bits(frac_bits) {}
    static const ParamTable<OrientationConfig>& params();
};

struct SinCos {
    std::int32_t sin_q = 0, cos_q = 0;
};

struct TruncatedMoments {
    std::int32_t m10 = 0, m01 = 0;  // sign + N magnitude bits each
};

// Drops the leading zero bits common to |m10| and |m01| (sign excluded), keeps the next N bits
// (zero-filled when fewer remain) and puts the sign back.
TruncatedMoments truncate_moments(std::int32_t m10, std::int32_t m01, int word_length);

// sin/cos from the truncated moments, rounded to nearest; (0, 0) moments give angle 0.
SinCos orientation(std::int32_t m10, std::int32_t m01, const OrientationConfig& cfg);

// The CSV's angle: atan2 of the fixed-point sin/cos, degrees in [0, 360).
double angle_degrees(const SinCos& sc);

}  // namespace orbvp
