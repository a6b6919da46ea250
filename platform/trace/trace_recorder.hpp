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
    std::uint64_t cycles = 0;           // busy cycles of the block, summed over the run
    int row = 0;                        // DetectRow, ShiftRow
    int items = 1;                      // commands in the run
    int count = 0;                      // StoreFeatures: records; LoadFrame: 0
    int fill_first = 0, fill_last = 0;  // Describe: Output Buffer records before the first, after the last
    BlockOp op = BlockOp::BeginLevel;
    std::int8_t level = 0;  // pyramid levels are few
    bool hold = false;      // a line buffer's hold (HOLD set over the span); its shifts are ShiftRow instants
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

// What became final (TraceRecorder::take): the records that start before `until`, per block and
// line buffer in start order (records that start together in the order the block finished
// them), and each initiator's bus runs that can no longer grow; of a run that still may, and
// began before `until`, its start.
struct TraceBatch {
    static constexpr std::uint64_t kNone = ~std::uint64_t(0);
    std::uint64_t until = 0;
    bool last = false;  // the end of the run: everything recorded
    std::vector<std::vector<BlockRecord>> blocks, line_buffers;
    std::vector<std::vector<BusRun>> bus;
    std::vector<std::uint64_t> bus_open;  // per initiator: that start, or kNone
};

class TraceRecorder {
public:
    struct Block {
        std::string name;
        std::string module;  // its SystemC name (soc.orb.dma): its scope in trace.vcd
        // In the order the block finished them, those not yet taken; a deque grows without a
        // vector's copy of everything at each doubling.
        std::deque<BlockRecord> records;
        int level = 0;                // of the last BeginLevel (line and feature commands carry none)
        int last_row = -1;            // line buffers: the last line shifted in
        bool held = false;            // line buffers: HOLD set (its record is records.back())
        std::uint64_t taken_end = 0;  // the latest end of a record taken
    };

    // Attaches to every accelerator block, the interconnect and both interrupt lines of `soc`.
    explicit TraceRecorder(Soc& soc);

    // A Control Unit command ran over [start, end] (forwarded from ControlUnit::on_command).
    void command(std::uint64_t start, std::uint64_t end) {
        late_ = late_ || start < taken_until_;
        commands_.push_back({start, end});
    }

    // Takes out what can no longer change, so that a long run's traces are written as it goes
    // instead of held: the records that start before `until`, given that nothing recorded later
    // starts before it (the caller's promise: `orbvp run` passes the time of the frame before
    // the one just reported, a whole frame back). A hold not yet released moves `until` back to
    // its start; a bus run that may still grow (it reaches `until`: a busy initiator's may span
    // frames) stays, only its start is told. take_all() at the end.
    TraceBatch take(std::uint64_t until);
    TraceBatch take_all();
    // A record arrived that starts before what was taken already: the promise was broken and the
    // traces written would differ from the run's.
    bool late() const { return late_; }

    // The records not taken yet (timeline.png reads the first frame's before they are).
    const std::vector<Block>& blocks() const { return blocks_; }
    // LB1, LB2 and LB3 (when the configuration has it): each shift a ShiftRow record of no
    // length at its time (row: the level line), each hold a record with `hold` set.
    const std::vector<Block>& line_buffers() const { return line_buffers_; }
    // Every command span of the run (16 bytes each, a few per frame).
    const std::vector<TraceSpan>& commands() const { return commands_; }
    // Per interconnect initiator port, the runs not taken yet; names from Soc::initiator_names().
    const std::vector<std::vector<BusRun>>& bus() const { return bus_; }
    const std::vector<std::string>& initiators() const { return initiators_; }
    // Every edge of the run (two per frame).
    const std::vector<IrqEdge>& orb_irq() const { return orb_irq_; }
    const std::vector<IrqEdge>& camera_irq() const { return camera_irq_; }
    // Seconds per kernel tick.
    double tick_s() const { return tick_s_; }
    // The SystemC names of the modules the other signals belong to (trace.vcd's scopes).
    struct Modules {
        std::string accelerator, camera, bus;
    };
    const Modules& modules() const { return modules_; }

private:
    void record(Block& b, const BlockCommand& c, std::uint64_t start, std::uint64_t end);
    void transaction(unsigned initiator, bool read, unsigned bytes, std::uint64_t start, std::uint64_t end);
    TraceBatch take(std::uint64_t until, bool last);

    std::vector<Block> blocks_, line_buffers_;
    int level_ = 0;  // of the last BeginLevel any block finished: the line buffers' level
    std::vector<TraceSpan> commands_;
    std::vector<std::vector<BusRun>> bus_;
    std::vector<std::uint64_t> bus_taken_end_;  // per initiator: the latest end of a run taken
    std::vector<std::string> initiators_;
    std::vector<IrqEdge> orb_irq_, camera_irq_;
    double tick_s_;
    Modules modules_;
    std::uint64_t taken_until_ = 0;
    bool late_ = false;
};

}  // namespace orbvp
