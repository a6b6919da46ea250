#include "platform/sweep/spec_values.hpp"

#include <cstdio>

#include "platform/soc/soc_config.hpp"

namespace orbvp {

std::string format_number(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.12g", v);
    return b;
}

ParamSet declared_parameters() {
    ParamSet p;
    SocConfig::declare(p);
    return p;
}

}  // namespace orbvp
