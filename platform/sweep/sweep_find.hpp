// A deadline question (`find:` spec): the smallest value of one parameter whose run meets
// `require`, by bisection (with -j workers, that many probes per round). The figures `require`
// names must be monotone in the parameter; the evaluated points are checked for it, and a
// non-monotone answer is reported instead of a value.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "platform/sweep/sweep_backend.hpp"

namespace orbvp {

struct FindOutcome {
    nlohmann::json answer;             // answer.json
    std::vector<PointRecord> records;  // every evaluated point, in parameter order
    bool answered = false;             // a value was found and the figures were monotone
};

FindOutcome run_find(const SweepSpec& spec, SweepBackend& backend, unsigned probes_per_round);

}  // namespace orbvp
