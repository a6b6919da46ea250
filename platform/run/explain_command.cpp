// `orbvp explain OUTDIR`: the latency budget of a run, from its report.json: per command of the
// command list its mean cycles, milliseconds, share of the frame and what bound it; then where
// the blocks stalled, by cause. Markdown tables, so they paste into a design note, or with
// --json the same rows (ReportTable: one set of keys for both).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "modules/accelerator/accel_config.hpp"
#include "platform/host/input_error.hpp"
#include "platform/run/command_budget.hpp"
#include "platform/run/explain_command.hpp"
#include "platform/run/report_table.hpp"
#include "platform/run/run_folder_report.hpp"

namespace orbvp {
namespace {

// The budget's rows: the commands (and the frame as their total), the stalls by cause.
ReportTable command_table() {
    return ReportTable({{"command", "command", "",
                         [](const nlohmann::json& r) {
                             const std::string command = r["command"].get<std::string>();
                             return r["level"].is_null() ? command : command + " " + r["level"].dump();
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
        const double clock_hz =
            report_field(report_field(report, "parameters", path), key_of(&AccelConfig::clock_hz), path + ".parameters")
                .get<double>();
        const CommandBudget budget = CommandBudget::of(report, path);
        if (budget.good_frames == 0) throw InputError(path + ": frames: no frame with status ok to explain");
        const double n = double(budget.good_frames), frame_cycles = budget.frame_cycles, latency_ms = budget.latency_ms;
        const double ms_per_cycle = 1e3 / clock_hz;

        ReportTable commands = command_table();
        double exposed_sum = 0;
        for (const CommandBudget::Command& c : budget.commands) {
            exposed_sum += c.exposed;
            commands.add({{"command", c.command},
                          {"level", c.has_level() ? nlohmann::json(c.level) : nlohmann::json()},
                          {"start_cycle", c.start},
                          {"cycles", c.cycles},
                          {"ms", c.cycles * ms_per_cycle},
                          {"share_pct", frame_cycles > 0 ? 100.0 * c.exposed / frame_cycles : 0.0},
                          {"bound_by", c.bound_by}});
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
                                        {"frames", budget.good_frames},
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
            o.outdir.c_str(), budget.good_frames, clock_hz / 1e6, frame_cycles, frame_cycles * ms_per_cycle,
            latency_ms);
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
