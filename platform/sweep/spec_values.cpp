#include "platform/sweep/spec_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "platform/soc/soc_config.hpp"

namespace orbvp {

std::string format_number(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.12g", v);
    return b;
}

std::string value_in_range(double low, double high, bool integer, double u) {
    if (!integer) return format_number(low + u * (high - low));
    const long long lo = std::llround(low), hi = std::llround(high);
    return std::to_string(lo + std::min<long long>(hi - lo, (long long)(u * double(hi - lo + 1))));
}

ParamSet declared_parameters() {
    ParamSet p;
    SocConfig::declare(p);
    return p;
}

}  // namespace orbvp
