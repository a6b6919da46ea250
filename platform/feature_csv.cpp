#include "platform/feature_csv.hpp"

#include <cmath>
#include <cstdio>

#include "modules/orientation/orientation_kernel.hpp"

namespace orbvp {

std::string descriptor_hex(const Descriptor& d) {
    static const char* digits = "0123456789abcdef";
    std::string s;
    for (std::uint8_t b : d) {
        s += digits[b >> 4];
        s += digits[b & 15];
    }
    return s;
}

std::string feature_csv(const std::vector<Feature>& features, const std::vector<double>& level_scale) {
    std::string out = std::string(kFeatureCsvHeader) + "\n";
    char line[256];
    for (const auto& f : features) {
        const double s = level_scale.at(f.level);
        double angle = std::round(angle_degrees({f.sin_q, f.cos_q}) * 1000.0) / 1000.0;
        if (angle >= 360.0) angle -= 360.0;  // 359.9996 prints as 0.000, never 360.000
        std::snprintf(line, sizeof line, "%d,%d,%d,%.2f,%.2f,%d,%.3f,", f.level, f.x, f.y, f.x * s, f.y * s, f.score, angle);
        out += line;
        out += descriptor_hex(f.descriptor);
        out += '\n';
    }
    return out;
}

}  // namespace orbvp
