// What the Control Unit did in one frame, in clock cycles from its START: each command of the
// command list with the block or resource that set its end. The report's frames[].commands
// and trace viewers read it. (The synchronized line buffers' holds are in the trace recorder:
// a list per frame here grew a long run by 32 KB a frame, and nothing read it.)
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace orbvp {

struct CommandRecord {
    std::string command;  // LOAD_FRAME, RESIZE, EXTRACT, SIGNAL
    int level = 0;
    std::uint64_t start_cycle = 0, end_cycle = 0;
    // detection, gaussian, descriptor_hold, output_buffer, ram1_port, bus, ddr, ...
    std::string bound_by;
};

struct FrameTimeline {
    std::vector<CommandRecord> commands;
    std::uint64_t cycles = 0;  // START to BUSY clear
};

}  // namespace orbvp
