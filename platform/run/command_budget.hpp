// The latency budget of a run's good frames, from report.json's frames[].commands: per command of
// the command list its mean start, cycles and exposed cycles (what it adds to the frame beyond
// the commands before it) and what bound it most often. `orbvp explain` prints it, `orbvp diff`
// compares two.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace orbvp {

struct CommandBudget {
    struct Command {
        std::string command;  // LOAD_FRAME, RESIZE, EXTRACT, SIGNAL
        int level = 0;
        double start = 0, cycles = 0, exposed = 0;  // means over the good frames
        std::string bound_by;                       // over the good frames, the most frequent
        bool has_level() const { return command != "LOAD_FRAME" && command != "SIGNAL"; }
        std::string name() const { return has_level() ? command + " " + std::to_string(level) : command; }
    };
    std::vector<Command> commands;
    std::size_t good_frames = 0;              // frames with status ok; 0: no budget
    double frame_cycles = 0, latency_ms = 0;  // means over the good frames

    // `report` read from `path`: refused (InputError naming the file and key) when frames[] is
    // not a non-empty list, a good frame lacks a figure, or the good frames' command lists differ.
    static CommandBudget of(const nlohmann::json& report, const std::string& path);
};

}  // namespace orbvp
