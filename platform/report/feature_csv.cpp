#include "platform/report/feature_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

#include "modules/orientation/orientation_kernel.hpp"

namespace orbvp {

namespace {

// Each writer puts its field at p and returns the end. A row is built in a buffer on the stack
// and appended once: the appends and capacity checks of a field at a time cost as much as the
// formatting (the CSVs of a run are written while it simulates).
char* put_hex(char* p, const Descriptor& d) {
    static const char* digits = "0123456789abcdef";
    for (std::uint8_t b : d) {
        *p++ = digits[b >> 4];
        *p++ = digits[b & 15];
    }
    return p;
}

template <class T>
char* put(char* p, T v) {
    return std::to_chars(p, p + 24, v).ptr;
}

// As printf's %.Nf (N = 1 to 3) writes it: the binary value rounded correctly to N decimals.
// std::to_chars with a precision is specified so, but it works through the value's exact
// expansion, which was most of writing the CSVs. Nearly every value here is a short decimal (a
// coordinate times the level's scale, an angle already rounded to 0.001) whose scaled value lies
// far from a rounding tie: then the nearest integer of v * 10^N is the correctly rounded answer,
// since the product's own rounding error (under 2^-12 below 2^40) cannot cross the tie.
// Anything else goes to to_chars.
char* put_fixed(char* p, double v, int decimals) {
    static constexpr std::uint64_t kPow10[] = {1, 10, 100, 1000};
    const double r = v * double(kPow10[decimals]);
    const double k = std::floor(r + 0.5);
    if (std::signbit(v) || !(r < 0x1p40) || !(std::abs(r - k) < 0.499))
        return std::to_chars(p, p + 48, v, std::chars_format::fixed, decimals).ptr;
    const std::uint64_t n = std::uint64_t(k), unit = kPow10[decimals];
    p = put(p, n / unit);
    *p = '.';
    for (int i = decimals, f = int(n % unit); i > 0; --i, f /= 10) p[i] = char('0' + f % 10);
    return p + decimals + 1;
}

}  // namespace

std::string descriptor_hex(const Descriptor& d) {
    std::string s(2 * d.size(), '0');
    put_hex(s.data(), d);
    return s;
}

std::string feature_csv(const std::vector<Feature>& features, const std::vector<double>& level_scale) {
    std::string out = std::string(kFeatureCsvHeader) + "\n";
    out.reserve(out.size() + features.size() * 112);  // a row is about 105 characters
    char row[256];  // 4 integers (<= 11 characters), 3 fixed numbers (<= 48), 64 hex digits, 8 separators
    for (const auto& f : features) {
        const double s = level_scale.at(f.level);
        double angle = std::round(angle_degrees({f.sin_q, f.cos_q}) * 1000.0) / 1000.0;
        if (angle >= 360.0) angle -= 360.0;  // 359.9996 prints as 0.000, never 360.000
        char* p = put(row, f.level);
        *p++ = ',';
        p = put(p, f.x);
        *p++ = ',';
        p = put(p, f.y);
        *p++ = ',';
        p = put_fixed(p, f.x * s, 2);
        *p++ = ',';
        p = put_fixed(p, f.y * s, 2);
        *p++ = ',';
        p = put(p, f.score);
        *p++ = ',';
        p = put_fixed(p, angle, 3);
        *p++ = ',';
        p = put_hex(p, f.descriptor);
        *p++ = '\n';
        out.append(row, std::size_t(p - row));
    }
    return out;
}

}  // namespace orbvp
