#include "platform/report/command_report.hpp"

namespace orbvp {

nlohmann::json commands_json(const FrameTimeline& t) {
    nlohmann::json out = nlohmann::json::array();
    for (const CommandRecord& c : t.commands)
        out.push_back({{"command", c.command},
                       {"level", c.level},
                       {"start_cycle", c.start_cycle},
                       {"end_cycle", c.end_cycle},
                       {"bound_by", c.bound_by}});
    return out;
}

}  // namespace orbvp
