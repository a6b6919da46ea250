// How the Control Unit schedules the pyramid's levels (`schedule.levels`): sequential runs the
// command list one command after the other; overlapped builds level k+1 (RESIZE k+1) while
// level k is extracted (EXTRACT k), a line at a time, both reaching RAM1 through its ports.
#pragma once
#include "tlm/config/param_table.hpp"

namespace orbvp {

enum class LevelOrder { Sequential, Overlapped };

struct LevelSchedule {
    LevelOrder levels;

    LevelSchedule() { params().set_defaults(*this); }
    static const ParamTable<LevelSchedule>& params();
    bool overlapped() const { return levels == LevelOrder::Overlapped; }
};

}  // namespace orbvp
