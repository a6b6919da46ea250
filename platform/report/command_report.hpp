// The Control Unit's frame timeline as report.json's frames[].commands:
// [{command, level, start_cycle, end_cycle, bound_by}, ...].
#pragma once
#include <nlohmann/json.hpp>

#include "modules/control_unit/command_timeline.hpp"

namespace orbvp {

nlohmann::json commands_json(const FrameTimeline& t);

}  // namespace orbvp
