// `orbvp explain OUTDIR`: the latency budget of a run, from its report.json: per command of the
// command list its mean cycles, milliseconds, share of the frame and what bound it; then where
// the blocks stalled, by cause. Markdown tables, so they paste into a design note.
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/host/input_error.hpp"
#include "platform/run/explain_command.hpp"
#include "modules/accelerator/accel_config.hpp"
#include "platform/run/point_runner.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace {

struct InputFault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

const nlohmann::json& field(const nlohmann::json& j, const std::string& key, const std::string& where) {
    if (!j.is_object() || !j.contains(key)) throw InputFault(where + "." + key + ": missing");
    return j[key];
}

struct Row {
    std::string command;
    int level = 0;
    double start = 0, cycles = 0, exposed = 0;
    std::map<std::string, int> bound_by;  // votes over the frames
};

// A report's pyramid level, refused unless it is one (a float beyond int's range cannot be cast).
int pyramid_level(const nlohmann::json& j, const std::string& where) {
    if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() > 255)
        throw InputFault(where + ": expected a pyramid level, an integer in [0, 255]");
    return int(j.get<long long>());
}

std::string with_level(const Row& r) {
    return r.command == "LOAD_FRAME" || r.command == "SIGNAL" ? r.command : r.command + " " + std::to_string(r.level);
}

}  // namespace

int run_explain(const ExplainOptions& o) {
    const std::string path = o.outdir + "/report.json";
    try {
        std::string text;
        try {
            text = read_input_file(path, "file", kMaxReportBytes);
        } catch (const FileError& e) {
            throw InputFault(std::string(e.what()) + " (is " + o.outdir + " the output folder of `orbvp run`?)");
        }
        nlohmann::json report;
        try {
            report = nlohmann::json::parse(text);
        } catch (const nlohmann::json::parse_error& e) {
            throw InputFault(path + ": not JSON: " + e.what());
        }
        const nlohmann::json& frames = field(report, "frames", path);
        if (!frames.is_array() || frames.empty()) throw InputFault(path + ": frames: expected a non-empty list");
        const double clock_hz =
            field(field(report, "parameters", path), key_of(&AccelConfig::clock_hz), path + ".parameters")
                .get<double>();
        std::vector<Row> rows;
        double frame_cycles = 0, latency_ms = 0;
        std::size_t good = 0;  // a frame that failed (frames[].status, see Faults) has no budget to explain
        for (std::size_t i = 0; i < frames.size(); ++i) {
            if (frames[i].contains("status") && frames[i]["status"] != "ok") continue;
            const std::string where = path + ": frames[" + std::to_string(i) + "]";
            const bool first = good++ == 0;
            const nlohmann::json& cmds = field(frames[i], "commands", where);
            frame_cycles += field(frames[i], "accelerator_cycles", where).get<double>();
            latency_ms += field(frames[i], "latency_ms", where).get<double>();
            if (first) rows.resize(cmds.size());
            if (cmds.size() != rows.size())
                throw InputFault(where + ".commands: " + std::to_string(cmds.size()) +
                                 " commands, the first good frame has " + std::to_string(rows.size()));
            double covered = 0;  // the frame up to here: a command only adds what lies beyond it
            for (std::size_t k = 0; k < cmds.size(); ++k) {
                const std::string cw = where + ".commands[" + std::to_string(k) + "]";
                Row& r = rows[k];
                const std::string name = field(cmds[k], "command", cw).get<std::string>();
                const int level = pyramid_level(field(cmds[k], "level", cw), cw + ".level");
                if (first) r.command = name, r.level = level;
                else if (name != r.command || level != r.level)
                    throw InputFault(cw + ": " + name + " differs from the first good frame's " + with_level(r));
                const double s = field(cmds[k], "start_cycle", cw).get<double>();
                const double e = field(cmds[k], "end_cycle", cw).get<double>();
                r.start += s;
                r.cycles += e - s;
                r.exposed += std::max(0.0, e - std::max(s, covered));
                covered = std::max(covered, e);
                ++r.bound_by[field(cmds[k], "bound_by", cw).get<std::string>()];
            }
        }
        if (good == 0) throw InputFault(path + ": frames: no frame with status ok to explain");
        const double n = double(good);
        frame_cycles /= n;
        latency_ms /= n;
        const double ms_per_cycle = 1e3 / clock_hz;
        std::printf(
            "Latency budget of %s: %zu frames, clock %.0f MHz, %.0f cycles = %.3f ms per frame on the "
            "accelerator, %.3f ms from START to the interrupt\n\n",
            o.outdir.c_str(), good, clock_hz / 1e6, frame_cycles, frame_cycles * ms_per_cycle, latency_ms);
        std::printf("| command | start cycle | cycles | ms | share | bound by |\n|---|---:|---:|---:|---:|---|\n");
        double exposed_sum = 0;
        for (const Row& r : rows) {
            std::string bound;
            int votes = 0;
            for (const auto& [b, v] : r.bound_by)
                if (v > votes) bound = b, votes = v;
            exposed_sum += r.exposed / n;
            std::printf("| %s | %.0f | %.0f | %.3f | %.1f %% | %s |\n", with_level(r).c_str(), r.start / n,
                        r.cycles / n, r.cycles / n * ms_per_cycle,
                        frame_cycles > 0 ? 100.0 * r.exposed / n / frame_cycles : 0.0, bound.c_str());
        }
        std::printf("| frame | 0 | %.0f | %.3f | 100.0 %% | |\n", frame_cycles, frame_cycles * ms_per_cycle);
        if (exposed_sum + 0.5 < frame_cycles)
            std::printf("\n%.0f cycles per frame lie between commands (command fetch).\n", frame_cycles - exposed_sum);
        std::printf(
            "\nshare = the cycles a command adds to the frame beyond the commands before it (overlapped "
            "commands add only what sticks out).\n\n");

        std::printf("| block | stall cause | cycles per frame | ms per frame |\n|---|---|---:|---:|\n");
        const nlohmann::json& modules = field(report, "modules", path);
        for (const auto& [name, m] : modules.items()) {
            if (!m.contains("stall_cycles_by_cause")) continue;
            for (const auto& [cause, v] : m["stall_cycles_by_cause"].items())
                std::printf("| %s | %s | %.0f | %.3f |\n", name.c_str(), cause.c_str(), v.get<double>() / n,
                            v.get<double>() / n * ms_per_cycle);
        }
        return 0;
    } catch (const InputFault& e) {
        std::cerr << "orbvp explain: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const nlohmann::json::exception& e) {
        std::cerr << "orbvp explain: " << path << ": unexpected content: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace orbvp
