// The accelerator's register map (offsets from its base; 32-bit, aligned accesses only).
// Declared once here; the Control Unit builds its RegisterBank from it and the table of
// docs/registers.md is generated from that bank (`orbvp regmap`).
#pragma once
#include <cstdint>

namespace orbvp::reg {

constexpr std::uint32_t ID = 0x000;          // RO "ORB1"
constexpr std::uint32_t VERSION = 0x004;     // RO
constexpr std::uint32_t CTRL = 0x008;        // RW: START, SOFT_RESET, CONTINUE (self-clearing), IRQ_EN
constexpr std::uint32_t STATUS = 0x00C;      // BUSY (RO) | DONE, ERROR, OVERFLOW (write 1 to clear)
constexpr std::uint32_t ERROR_CODE = 0x010;  // RO: why STATUS.ERROR is set
constexpr std::uint32_t FRAME_ADDR = 0x020;
constexpr std::uint32_t FRAME_WIDTH = 0x024;
constexpr std::uint32_t FRAME_HEIGHT = 0x028;
constexpr std::uint32_t FRAME_STRIDE = 0x02C;
constexpr std::uint32_t OUT_ADDR = 0x030;
constexpr std::uint32_t OUT_CAPACITY = 0x034;  // feature records that fit at OUT_ADDR
constexpr std::uint32_t FAST_THRESHOLD = 0x040;
constexpr std::uint32_t LEVELS = 0x044;
constexpr std::uint32_t MAX_PER_LEVEL = 0x048;
constexpr std::uint32_t WORD_LENGTH = 0x04C;  // RO: synthesised orientation word length
constexpr std::uint32_t FEATURES_TOTAL = 0x080;
constexpr std::uint32_t DROPPED_TOTAL = 0x084;
constexpr std::uint32_t FRAME_CYCLES_LO = 0x088;
constexpr std::uint32_t FRAME_CYCLES_HI = 0x08C;
constexpr std::uint32_t FEATURES_L0 = 0x100;  // RO, one per level, 4 bytes apart (8 levels)
constexpr std::uint32_t DROPPED_L0 = 0x120;   // RO, one per level

constexpr std::uint32_t CTRL_START = 1u << 0;
constexpr std::uint32_t CTRL_SOFT_RESET = 1u << 1;
constexpr std::uint32_t CTRL_IRQ_EN = 1u << 2;
// With START: the frame goes on (its levels, records and counters kept), for a driver that
// programs and starts one level at a time.
constexpr std::uint32_t CTRL_CONTINUE = 1u << 3;
constexpr std::uint32_t STATUS_BUSY = 1u << 0;
constexpr std::uint32_t STATUS_DONE = 1u << 1;
constexpr std::uint32_t STATUS_ERROR = 1u << 2;
constexpr std::uint32_t STATUS_OVERFLOW = 1u << 3;

constexpr std::uint32_t ID_VALUE = 0x4F524231;  // "ORB1"
constexpr std::uint32_t VERSION_VALUE = 0x00010000;
constexpr int kMaxLevelRegisters = 8;

enum ErrorCode : std::uint32_t {
    ERR_NONE = 0,
    ERR_START_WHILE_BUSY = 1,
    ERR_BAD_GEOMETRY = 2,  // width/height outside [64, max] or stride < width
    ERR_FRAME_OUTSIDE_DDR = 3,
    ERR_OUTPUT_OUTSIDE_DDR = 4,  // also OUT_CAPACITY = 0
    ERR_BUFFERS_OVERLAP = 5,
    ERR_BAD_PARAMETER = 6,  // LEVELS, FAST_THRESHOLD or MAX_PER_LEVEL out of range
    ERR_BAD_COMMAND = 7,
    ERR_BUS = 8,  // a DMA transfer got an error response
};

}  // namespace orbvp::reg
