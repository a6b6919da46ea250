#include "platform/run/command_budget.hpp"

#include <algorithm>
#include <map>

#include "platform/host/input_error.hpp"
#include "platform/run/run_folder_report.hpp"

namespace orbvp {
namespace {

// A report's pyramid level, refused unless it is one (a float beyond int's range cannot be cast).
int pyramid_level(const nlohmann::json& j, const std::string& where) {
    if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() > 255)
        throw InputError(where + ": expected a pyramid level, an integer in [0, 255]");
    return int(j.get<long long>());
}

}  // namespace

CommandBudget CommandBudget::of(const nlohmann::json& report, const std::string& path) {
    const nlohmann::json& frames = report_field(report, "frames", path);
    if (!frames.is_array() || frames.empty()) throw InputError(path + ": frames: expected a non-empty list");
    CommandBudget b;
    std::vector<std::map<std::string, int>> votes;  // per command, bound_by over the frames
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (frames[i].contains("status") && frames[i]["status"] != "ok") continue;  // a failed frame has no budget
        const std::string where = path + ": frames[" + std::to_string(i) + "]";
        const bool first = b.good_frames++ == 0;
        const nlohmann::json& cmds = report_field(frames[i], "commands", where);
        b.frame_cycles += report_field(frames[i], "accelerator_cycles", where).get<double>();
        b.latency_ms += report_field(frames[i], "latency_ms", where).get<double>();
        if (first) b.commands.resize(cmds.size()), votes.resize(cmds.size());
        if (cmds.size() != b.commands.size())
            throw InputError(where + ".commands: " + std::to_string(cmds.size()) +
                             " commands, the first good frame has " + std::to_string(b.commands.size()));
        double covered = 0;  // the frame up to here: a command only adds what lies beyond it
        for (std::size_t k = 0; k < cmds.size(); ++k) {
            const std::string cw = where + ".commands[" + std::to_string(k) + "]";
            Command& c = b.commands[k];
            const std::string name = report_field(cmds[k], "command", cw).get<std::string>();
            const int level = pyramid_level(report_field(cmds[k], "level", cw), cw + ".level");
            if (first) c.command = name, c.level = level;
            else if (name != c.command || level != c.level)
                throw InputError(cw + ": " + name + " differs from the first good frame's " + c.name());
            const double s = report_field(cmds[k], "start_cycle", cw).get<double>();
            const double e = report_field(cmds[k], "end_cycle", cw).get<double>();
            c.start += s;
            c.cycles += e - s;
            c.exposed += std::max(0.0, e - std::max(s, covered));
            covered = std::max(covered, e);
            ++votes[k][report_field(cmds[k], "bound_by", cw).get<std::string>()];
        }
    }
    if (b.good_frames == 0) return b;
    const double n = double(b.good_frames);
    b.frame_cycles /= n;
    b.latency_ms /= n;
    for (std::size_t k = 0; k < b.commands.size(); ++k) {
        Command& c = b.commands[k];
        c.start /= n, c.cycles /= n, c.exposed /= n;
        int most = 0;
        for (const auto& [cause, v] : votes[k])
            if (v > most) c.bound_by = cause, most = v;
    }
    return b;
}

}  // namespace orbvp
