#include "platform/feature_csv.hpp"

#include <charconv>
#include <cmath>

#include "modules/orientation/orientation_kernel.hpp"

namespace orbvp {

namespace {

void append_hex(std::string& out, const Descriptor& d) {
    static const char* digits = "0123456789abcdef";
    char hex[2 * std::tuple_size_v<Descriptor>];
    for (std::size_t i = 0; i < d.size(); ++i) {
        hex[2 * i] = digits[d[i] >> 4];
        hex[2 * i + 1] = digits[d[i] & 15];
    }
    out.append(hex, sizeof hex);
}

}  // namespace

std::string descriptor_hex(const Descriptor& d) {
    std::string s;
    append_hex(s, d);
    return s;
}

namespace {

template <class T>
void append(std::string& out, T v) {
    char b[32];
    out.append(b, std::to_chars(b, b + sizeof b, v).ptr);
}
// As printf's %.Nf writes it (std::to_chars with a precision is specified so), without
// printf's per-call parsing and locale work, which was most of writing the CSVs.
void append_fixed(std::string& out, double v, int decimals) {
    char b[64];
    out.append(b, std::to_chars(b, b + sizeof b, v, std::chars_format::fixed, decimals).ptr);
}

}  // namespace

std::string feature_csv(const std::vector<Feature>& features, const std::vector<double>& level_scale) {
    std::string out = std::string(kFeatureCsvHeader) + "\n";
    out.reserve(out.size() + features.size() * 112);  // a row is about 105 characters
    for (const auto& f : features) {
        const double s = level_scale.at(f.level);
        double angle = std::round(angle_degrees({f.sin_q, f.cos_q}) * 1000.0) / 1000.0;
        if (angle >= 360.0) angle -= 360.0;  // 359.9996 prints as 0.000, never 360.000
        append(out, f.level);
        out += ',';
        append(out, f.x);
        out += ',';
        append(out, f.y);
        out += ',';
        append_fixed(out, f.x * s, 2);
        out += ',';
        append_fixed(out, f.y * s, 2);
        out += ',';
        append(out, f.score);
        out += ',';
        append_fixed(out, angle, 3);
        out += ',';
        append_hex(out, f.descriptor);
        out += '\n';
    }
    return out;
}

}  // namespace orbvp
