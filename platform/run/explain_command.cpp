// `orbvp explain OUTDIR`: the latency budget of a run, from its report.json: per command of the
// command list its mean cycles, milliseconds, share of the frame and what bound it; then where
// the blocks stalled, by cause. Markdown tables, so they paste into a design note, or with
// --json the same rows (ReportTable: one set of keys for both).
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "modules/accelerator/accel_config.hpp"
#include "platform/host/input_error.hpp"
#include "platform/run/explain_command.hpp"
#include "platform/run/report_table.hpp"
#include "platform/run/run_folder_report.hpp"

namespace orbvp {
namespace {

struct Row {
    std::string command;
    int level = 0;
    double start = 0, cycles = 0, exposed = 0;
    std::map<std::string, int> bound_by;  // votes over the frames
};

// A report's pyramid level, refused unless it is one (a float beyond int's range cannot be cast).
int pyramid_level(const nlohmann::json& j, const std::string& where) {
    if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() > 255)
        throw InputError(where + ": expected a pyramid level, an integer in [0, 255]");
    return int(j.get<long long>());
}

bool has_level(const std::string& command) { return command != "LOAD_FRAME" && command != "SIGNAL"; }

std::string with_level(const std::string& command, int level) {
    return has_level(command) ? command + " " + std::to_string(level) : command;
}

// The budget's rows: the commands (and the frame as their total), the stalls by cause.
ReportTable command_table() {
    return ReportTable({{"command", "command", "",
                         [](const nlohmann::json& r) {
                             return r["level"].is_null()
                                        ? r["command"].get<std::string>()
                                        : with_level(r["command"].get<std::string>(), r["level"].get<int>());
                         }},
                        {"start_cycle", "start cycle", "%.0f"},
                        {"cycles", "cycles", "%.0f"},
                        {"ms", "ms", "%.3f"},
                        {"share_pct", "share", "%.1f %%"},
                        {"bound_by", "bound by", ""}});
}
ReportTable stall_table() {
    return ReportTable({{"block", "block", ""},
                        {"cause", "stall cause", ""},
                        {"cycles_per_frame", "cycles per frame", "%.0f"},
                        {"ms_per_frame", "ms per frame", "%.3f"}});
}

}  // namespace

int run_explain(const ExplainOptions& o) {
    const std::string path = o.outdir + "/report.json";
    try {
        const nlohmann::json report = load_run_report(o.outdir);
        const nlohmann::json& frames = report_field(report, "frames", path);
        if (!frames.is_array() || frames.empty()) throw InputError(path + ": frames: expected a non-empty list");
        const double clock_hz =
            report_field(report_field(report, "parameters", path), key_of(&AccelConfig::clock_hz), path + ".parameters")
                .get<double>();
        std::vector<Row> rows;
        double frame_cycles = 0, latency_ms = 0;
        std::size_t good = 0;  // a frame that failed (frames[].status, see Faults) has no budget to explain
        for (std::size_t i = 0; i < frames.size(); ++i) {
            if (frames[i].contains("status") && frames[i]["status"] != "ok") continue;
            const std::string where = path + ": frames[" + std::to_string(i) + "]";
            const bool first = good++ == 0;
            const nlohmann::json& cmds = report_field(frames[i], "commands", where);
            frame_cycles += report_field(frames[i], "accelerator_cycles", where).get<double>();
            latency_ms += report_field(frames[i], "latency_ms", where).get<double>();
            if (first) rows.resize(cmds.size());
            if (cmds.size() != rows.size())
                throw InputError(where + ".commands: " + std::to_string(cmds.size()) +
                                 " commands, the first good frame has " + std::to_string(rows.size()));
            double covered = 0;  // the frame up to here: a command only adds what lies beyond it
            for (std::size_t k = 0; k < cmds.size(); ++k) {
                const std::string cw = where + ".commands[" + std::to_string(k) + "]";
                Row& r = rows[k];
                const std::string name = report_field(cmds[k], "command", cw).get<std::string>();
                const int level = pyramid_level(report_field(cmds[k], "level", cw), cw + ".level");
                if (first) r.command = name, r.level = level;
                else if (name != r.command || level != r.level)
                    throw InputError(cw + ": " + name + " differs from the first good frame's " +
                                     with_level(r.command, r.level));
                const double s = report_field(cmds[k], "start_cycle", cw).get<double>();
                const double e = report_field(cmds[k], "end_cycle", cw).get<double>();
                r.start += s;
                r.cycles += e - s;
                r.exposed += std::max(0.0, e - std::max(s, covered));
                covered = std::max(covered, e);
                ++r.bound_by[report_field(cmds[k], "bound_by", cw).get<std::string>()];
            }
        }
        if (good == 0) throw InputError(path + ": frames: no frame with status ok to explain");
        const double n = double(good);
        frame_cycles /= n;
        latency_ms /= n;
        const double ms_per_cycle = 1e3 / clock_hz;

        ReportTable commands = command_table();
        double exposed_sum = 0;
        for (const Row& r : rows) {
            std::string bound;
            int votes = 0;
            for (const auto& [b, v] : r.bound_by)
                if (v > votes) bound = b, votes = v;
            exposed_sum += r.exposed / n;
            commands.add({{"command", r.command},
                          {"level", has_level(r.command) ? nlohmann::json(r.level) : nlohmann::json()},
                          {"start_cycle", r.start / n},
                          {"cycles", r.cycles / n},
                          {"ms", r.cycles / n * ms_per_cycle},
                          {"share_pct", frame_cycles > 0 ? 100.0 * r.exposed / n / frame_cycles : 0.0},
                          {"bound_by", bound}});
        }
        const nlohmann::json frame = {{"command", "frame"},
                                      {"level", nullptr},
                                      {"start_cycle", 0},
                                      {"cycles", frame_cycles},
                                      {"ms", frame_cycles * ms_per_cycle},
                                      {"share_pct", 100.0},
                                      {"bound_by", nullptr}};
        ReportTable stalls = stall_table();
        for (const auto& [name, m] : report_field(report, "modules", path).items()) {
            if (!m.contains("stall_cycles_by_cause")) continue;
            for (const auto& [cause, v] : m["stall_cycles_by_cause"].items())
                stalls.add({{"block", name},
                            {"cause", cause},
                            {"cycles_per_frame", v.get<double>() / n},
                            {"ms_per_frame", v.get<double>() / n * ms_per_cycle}});
        }
        const double between = frame_cycles - exposed_sum;  // command fetch

        if (o.json) {
            const nlohmann::json out = {{"outdir", o.outdir},
                                        {"frames", good},
                                        {"clock_hz", clock_hz},
                                        {"frame_cycles", frame_cycles},
                                        {"frame_ms", frame_cycles * ms_per_cycle},
                                        {"latency_ms", latency_ms},
                                        {"commands", commands.rows()},
                                        {"frame", frame},
                                        {"between_commands_cycles", between},
                                        {"stalls", stalls.rows()}};
            std::cout << out.dump(2) << "\n";
            return 0;
        }
        std::printf(
            "Latency budget of %s: %zu frames, clock %.0f MHz, %.0f cycles = %.3f ms per frame on the "
            "accelerator, %.3f ms from START to the interrupt\n\n",
            o.outdir.c_str(), good, clock_hz / 1e6, frame_cycles, frame_cycles * ms_per_cycle, latency_ms);
        std::printf("%s%s", commands.markdown().c_str(), commands.markdown_row(frame).c_str());
        if (exposed_sum + 0.5 < frame_cycles)
            std::printf("\n%.0f cycles per frame lie between commands (command fetch).\n", between);
        std::printf(
            "\nshare = the cycles a command adds to the frame beyond the commands before it (overlapped "
            "commands add only what sticks out).\n\n");
        std::printf("%s", stalls.markdown().c_str());
        return 0;
    } catch (const InputError& e) {
        std::cerr << "orbvp explain: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const nlohmann::json::exception& e) {
        std::cerr << "orbvp explain: " << path << ": unexpected content: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace orbvp
