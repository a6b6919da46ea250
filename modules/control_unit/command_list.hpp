// The Control Unit's command list: 32-bit words the driver writes into the Instruction Memory,
// executed from word 0 until END. Word = opcode[31:28] | level[27:24] | 0[23:0].
//   END          stop; BUSY clears
//   LOAD_FRAME   DMA the frame (FRAME_* registers) from DDR into RAM1 level 0
//   RESIZE k     build level k (1 <= k < LEVELS) in RAM1 from level k-1
//   EXTRACT k    detect, orient, smooth and describe level k through the synchronized line
//                buffers; records stream out to DDR at OUT_ADDR
//   SIGNAL       set STATUS.DONE and raise the interrupt (if CTRL.IRQ_EN)
// A START with CTRL.CONTINUE runs the list again from word 0 in the same frame (its levels,
// records and counters kept): a driver may run the frame a level at a time.
//   5..15 k      a registered block's command on level k (modules/accelerator/block_registry.hpp)
// An unknown opcode, a level out of range or not yet built, or running past the memory without
// END stops the frame with STATUS.ERROR and ERROR_CODE = BAD_COMMAND.
#pragma once
#include <cstdint>
#include <vector>

namespace orbvp {

enum class Opcode : std::uint32_t { End = 0, LoadFrame = 1, Resize = 2, Extract = 3, Signal = 4 };
// The opcodes registered blocks take.
constexpr Opcode kFirstBlockOpcode = Opcode(5);
constexpr std::uint32_t kLastOpcode = 15;

constexpr std::uint32_t encode_command(Opcode op, int level = 0) {
    return std::uint32_t(op) << 28 | (std::uint32_t(level) & 0xF) << 24;
}
constexpr Opcode command_opcode(std::uint32_t word) { return Opcode(word >> 28); }
constexpr int command_level(std::uint32_t word) { return int((word >> 24) & 0xF); }

constexpr int kInstructionMemoryWords = 256;

// Level k's commands: level 0 is loaded, level k > 0 built from level k-1; then it is extracted.
inline void append_level(std::vector<std::uint32_t>& p, int k) {
    p.push_back(k == 0 ? encode_command(Opcode::LoadFrame) : encode_command(Opcode::Resize, k));
    p.push_back(encode_command(Opcode::Extract, k));
}

// The usual program: load, then for each level build it and extract it, then signal.
inline std::vector<std::uint32_t> standard_program(int levels) {
    std::vector<std::uint32_t> p;
    for (int k = 0; k < levels; ++k) append_level(p, k);
    p.push_back(encode_command(Opcode::Signal));
    p.push_back(encode_command(Opcode::End));
    return p;
}

// One level's program, for a driver that starts each level itself (level 0 with START, the
// others with START | CONTINUE) and waits for its interrupt before it programs the next.
inline std::vector<std::uint32_t> level_program(int level) {
    std::vector<std::uint32_t> p;
    append_level(p, level);
    p.push_back(encode_command(Opcode::Signal));
    p.push_back(encode_command(Opcode::End));
    return p;
}

}  // namespace orbvp
