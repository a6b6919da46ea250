// What a run's timeline traces (trace.json, trace.vcd, timeline.png) are made of, recorded while
// the SoC runs through the observers of the blocks, the bus and the interrupt lines: each line a
// block processed (detection, the Gaussian stage), the features a block worked through back to
// back as one run (a descriptor hold, an orientation burst), every other block command, the bus
// transactions of each initiator (those in flight back to back as one run), the Control Unit's
// command spans and the interrupt lines' edges, and each line buffer's shifts and holds. Times are the kernel's ticks
// (sc_time::value()), so the waveform is exact. Without a recorder the observers stay unset.
#pragma once
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "modules/common/block_command.hpp"

namespace orbvp {

class Soc;

struct TraceSpan {
    std::uint64_t start = 0, end = 0;  // kernel ticks
};

// A block command, or a run of back-to-back Describe / Orient commands of one level. 48 bytes,
// the small fields last: a long run records every line of every frame.
struct BlockRecord {
    TraceSpan span;
    std::uint64_t cycles = 0;  // busy cycles of the block, summed over the run
    int row = 0;               // DetectRow, ShiftRow
    int items = 1;             // commands in the run
    int count = 0;             // StoreFeatures: records; LoadFrame: 0
    int fill_first = 0, fill_last = 0;  // Describe: Output Buffer records before the first, after the last
    BlockOp op = BlockOp::BeginLevel;
    std::int8_t level = 0;     // pyramid levels are few
    bool hold = false;         // a line buffer's hold (HOLD set over the span); its shifts are ShiftRow instants
};

struct BusRun {
    TraceSpan span;
    unsigned transactions = 0, reads = 0, writes = 0;
    std::uint64_t bytes = 0;
};

struct IrqEdge {
    std::uint64_t tick = 0;
    bool level = false;
};

class TraceRecorder {
public:
    struct Block {
        std::string name;
        // In the order the block finished them; a deque grows without a vector's copy of
        // everything at each doubling (a long run's peak).
        std::deque<BlockRecord> records;
        int level = 0;                     // of the last BeginLevel (line and feature commands carry none)
    };

    // Attaches to every accelerator block, the interconnect and both interrupt lines of `soc`.
    explicit TraceRecorder(Soc& soc);

    // A Control Unit command ran over [start, end] (forwarded from ControlUnit::on_command).
    void command(std::uint64_t start, std::uint64_t end) { commands_.push_back({start, end}); }

    const std::vector<Block>& blocks() const { return blocks_; }
    // LB1, LB2 and LB3 (when the configuration has it): each shift a ShiftRow record of no
    // length at its time (row: the level line), each hold a record with `hold` set.
    const std::vector<Block>& line_buffers() const { return line_buffers_; }
    const std::vector<TraceSpan>& commands() const { return commands_; }
    // Per interconnect initiator port; names from Soc::initiator_names().
    const std::vector<std::vector<BusRun>>& bus() const { return bus_; }
    const std::vector<std::string>& initiators() const { return initiators_; }
    const std::vector<IrqEdge>& orb_irq() const { return orb_irq_; }
    const std::vector<IrqEdge>& camera_irq() const { return camera_irq_; }
    // Seconds per kernel tick.
    double tick_s() const { return tick_s_; }

private:
    void record(Block& b, const BlockCommand& c, std::uint64_t start, std::uint64_t end);
    void transaction(unsigned initiator, bool read, unsigned bytes, std::uint64_t start, std::uint64_t end);

    std::vector<Block> blocks_, line_buffers_;
    int level_ = 0;  // of the last BeginLevel any block finished: the line buffers' level
    std::vector<TraceSpan> commands_;
    std::vector<std::vector<BusRun>> bus_;
    std::vector<std::string> initiators_;
    std::vector<IrqEdge> orb_irq_, camera_irq_;
    double tick_s_;
};

}  // namespace orbvp
