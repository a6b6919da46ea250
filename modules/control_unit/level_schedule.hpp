// How the Control Unit schedules the pyramid's levels (`schedule.levels`): sequential runs the
// command list one command after the other; overlapped builds level k+1 (RESIZE k+1) while
// level k is extracted (EXTRACT k), a line at a time, both reaching RAM1 through its ports;
// streamed (with input.path = ddr_stream) streams each level from DDR through detection, the
// Gaussian and the resize at once, the resize's lines going back to DDR as the next level.
#pragma once
#include "tlm/config/param_table.hpp"

namespace orbvp {

enum class LevelOrder { Sequential, Overlapped, Streamed };

struct LevelSchedule {
    LevelOrder levels;

    LevelSchedule() { params().set_defaults(*this); }
    static const ParamTable<LevelSchedule>& params();
    bool overlapped() const { return levels == LevelOrder::Overlapped; }
    bool streamed() const { return levels == LevelOrder::Streamed; }
    // EXTRACT k runs RESIZE k+1 beside it, a line at a time.
    bool resize_beside_extract() const { return overlapped() || streamed(); }
};

}  // namespace orbvp
