// How a sweep spec's values are written and checked, shared by its reader and its points.
#pragma once
#include <string>

#include "tlm/config/param_set.hpp"

namespace orbvp {

// A number as results.csv shows it and --set passes it: 12 significant digits (1.1, not
// 1.1000000000000001).
std::string format_number(double v);

// The value at `u` (0..1) of the range [low, high] as a point passes it: an integer range takes
// each whole value with equal odds; a real one is written by format_number.
std::string value_in_range(double low, double high, bool integer, double u);

// Every parameter a point may set, at its default.
ParamSet declared_parameters();

}  // namespace orbvp
