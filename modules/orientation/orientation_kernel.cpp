#include "modules/orientation/orientation_kernel.hpp"

#include <cmath>
#include <cstdlib>

namespace orbvp {

namespace {

// An unsigned 128-bit value as two 64-bit halves: a^2 + b^2 shifted by 2F reaches 2^83 (N = 21,
// F = 20), and 32-bit ARM (the firmware of extractor.engine=arm) has no 128-bit integer type.
struct Wide {
    std::uint64_t hi, lo;
    bool operator>(const Wide& o) const { return hi != o.hi ? hi > o.hi : lo > o.lo; }
};

Wide shifted(std::uint64_t v, int k) { return k == 0 ? Wide{0, v} : Wide{v >> (64 - k), v << k}; }  // 0 <= k < 64

Wide square(std::uint64_t r) {
    const std::uint64_t a = r >> 32, b = r & 0xFFFFFFFFu, ab = a * b, lo = b * b + (ab << 33);
    return {a * a + (ab >> 31) + (lo < b * b ? 1 : 0), lo};
}

// floor(sqrt(v)), what the hardware's bit-serial square-root unit delivers: a floating
// estimate corrected to the exact integer, so the result does not depend on rounding.
std::uint64_t isqrt(const Wide& v) {
    auto r = std::uint64_t(std::sqrt(double(v.hi) * 18446744073709551616.0 + double(v.lo)));
    while (r > 0 && square(r) > v) --r;
    while (!(square(r + 1) > v)) ++r;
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
    const std::int64_t r =
        std::int64_t(isqrt(shifted(std::uint64_t(a * a + b * b), 2 * cfg.frac_bits)));  // sqrt(a^2+b^2) in Q.F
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
