#include "modules/control_unit/level_schedule.hpp"

namespace orbvp {

const ParamTable<LevelSchedule>& LevelSchedule::params() {
    static const auto table = ParamTable<LevelSchedule>().choice(
        "schedule.levels", &LevelSchedule::levels,
        {{"sequential", LevelOrder::Sequential}, {"overlapped", LevelOrder::Overlapped}},
        "sequential: the command list's commands one after the other; overlapped: RESIZE k+1 runs "
        "while EXTRACT k does, a line at a time, contending for RAM1's ports (the paper is silent)");
    return table;
}

}  // namespace orbvp
