// How a sweep spec's values are written and checked, shared by its reader and its points.
#pragma once
#include <string>

#include "tlm/config/param_set.hpp"

namespace orbvp {

// A number as results.csv shows it and --set passes it: 12 significant digits (1.1, not
// 1.1000000000000001).
std::string format_number(double v);

// Every parameter a point may set, at its default.
ParamSet declared_parameters();

}  // namespace orbvp
