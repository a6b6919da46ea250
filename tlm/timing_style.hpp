#pragma once
// The platform's two timing styles: loosely timed for software teams (temporal
// decoupling, annotated delays, no wait), approximately timed for architects (real waits,
// contention resolved in simulated time).

#include <stdexcept>
#include <string>

namespace orbvp {

enum class TimingStyle { LooselyTimed, ApproximatelyTimed };

inline const char* to_string(TimingStyle s) { return s == TimingStyle::LooselyTimed ? "lt" : "at"; }

// Accepts the report/scenario spelling ("lt", "at") and the long names.
inline TimingStyle timing_style_from_string(const std::string& s) {
    if (s == "lt" || s == "loosely_timed" || s == "LooselyTimed") return TimingStyle::LooselyTimed;
    if (s == "at" || s == "approximately_timed" || s == "ApproximatelyTimed") return TimingStyle::ApproximatelyTimed;
    throw std::invalid_argument("unknown timing style '" + s + "' (expected lt or at)");
}

}  // namespace orbvp
