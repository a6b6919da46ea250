#include "modules/control_unit/level_schedule.hpp"

namespace orbvp {

const ParamTable<LevelSchedule>& LevelSchedule::params() {
    static const auto table = ParamTable<LevelSchedule>().choice("schedule.levels", &LevelSchedule::levels,
                                                                 {{"sequential", LevelOrder::Sequential},
                                                                  {"overlapped", LevelOrder::Overlapped},
                                                                  {"streamed", LevelOrder::Streamed}},
                                                                 "sequential: the command list's commands one after "
                                                                 "the other; overlapped: RESIZE k+1 runs "
                                                                 "while EXTRACT k does, a line at a time, contending "
                                                                 "for RAM1's ports (the paper is silent); streamed: "
                                                                 "each level streams from DDR through detection, the "
                                                                 "Gaussian and the resize at once and the resized "
                                                                 "level goes back to DDR as the next level's stream "
                                                                 "(no RAM1; with input.path = ddr_stream only)");
    return table;
}

}  // namespace orbvp
