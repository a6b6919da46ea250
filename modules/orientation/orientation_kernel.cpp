#include "modules/orientation/orientation_kernel.hpp"

#include <cmath>
#include <cstdlib>

#include "tlm/config/param_table.hpp"

namespace orbvp {

const ParamTable<OrientationConfig>& OrientationConfig::params() {
    static const auto table =
        ParamTable<OrientationConfig>()
            .integer("orientation.word_length", &OrientationConfig::word_length, 8, 4, 21, "bits",
                     "N, bits kept of the moments after dropping common leading zeros (paper: 8)")
            .integer("orientation.frac_bits", &OrientationConfig::frac_bits, 14, 6, 20, "bits",
                     "fraction bits of sin/cos in RAM2: Q1.14 fits a 16-bit word (paper silent)")
            .range(12, 15, "assumption: Q1.12 to Q1.15, the fractions a 16-bit word holds with the sign");
    return table;
}

OrientationConfig::OrientationConfig() { params().set_defaults(*this); }
namespace {

// floor(sqrt(v)), what the hardware's bit-serial square-root unit delivers: a floating
// estimate corrected to the exact integer, so the result does not depend on rounding.
std::uint64_t isqrt(unsigned __int128 v) {
    auto r = std::uint64_t(std::sqrt(static_cast<long double>(v)));
    while (r > 0 && (unsigned __int128)r * r > v) --r;
    while ((unsigned __int128)(r + 1) * (r + 1) <= v) ++r;
    return r;
}

int bit_length(std::uint32_t v) {
    int n = 0;
    while (v) {
        ++n;
        v >>= 1;
    }
    return n;
}

}  // namespace

TruncatedMoments truncate_moments(std::int32_t m10, std::int32_t m01, int n) {
    const std::uint32_t a = std::uint32_t(std::abs(m10)), b = std::uint32_t(std::abs(m01));
    const int used = bit_length(a | b);
    auto keep = [&](std::uint32_t mag) { return used >= n ? mag >> (used - n) : mag << (n - used); };
    const std::int32_t ta = std::int32_t(keep(a)), tb = std::int32_t(keep(b));
    return {m10 < 0 ? -ta : ta, m01 < 0 ? -tb : tb};
}

SinCos orientation(std::int32_t m10, std::int32_t m01, const OrientationConfig& cfg) {
    const TruncatedMoments t = truncate_moments(m10, m01, cfg.word_length);
    const std::int64_t one = std::int64_t(1) << cfg.frac_bits;
    if (t.m10 == 0 && t.m01 == 0) return {0, std::int32_t(one)};
    const std::int64_t a = t.m10, b = t.m01;
    const unsigned __int128 norm2 = (unsigned __int128)(a * a + b * b) << (2 * cfg.frac_bits);
    const std::int64_t r = std::int64_t(isqrt(norm2));  // sqrt(a^2+b^2) in Q.F
    auto divide = [&](std::int64_t num) {
        const std::int64_t q = ((std::llabs(num) << (2 * cfg.frac_bits)) + r / 2) / r;
        const std::int64_t c = q > one ? one : q;
        return std::int32_t(num < 0 ? -c : c);
    };
    return {divide(b), divide(a)};
}

double angle_degrees(const SinCos& sc) {
    double deg = std::atan2(double(sc.sin_q), double(sc.cos_q)) * (180.0 / M_PI);
    if (deg < 0) deg += 360.0;
    if (deg >= 360.0) deg -= 360.0;
    return deg;
}

}  // namespace orbvp
