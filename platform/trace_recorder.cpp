#include "platform/trace_recorder.hpp"

#include <algorithm>

#include "platform/soc.hpp"

namespace orbvp {

TraceRecorder::TraceRecorder(Soc& soc)
    : bus_(Soc::initiator_names().size()), initiators_(Soc::initiator_names()),
      tick_s_(sc_core::sc_get_time_resolution().to_seconds()) {
    const std::vector<AcceleratorBlock*> blocks = soc.orb.blocks();
    blocks_.reserve(blocks.size());  // the observers keep references into it
    for (AcceleratorBlock* b : blocks) {
        blocks_.push_back({b->basename(), {}});
        Block& mine = blocks_.back();
        b->on_command_done([this, &mine](const BlockCommand& c, const sc_core::sc_time& a, const sc_core::sc_time& e) {
            record(mine, c, a.value(), e.value());
        });
    }
    line_buffers_.reserve(3);
    for (LineBufferModule* lb : {&soc.orb.lb1, &soc.orb.lb2, soc.orb.lb3.get()}) {
        if (!lb) continue;
        line_buffers_.push_back({lb->basename(), {}});
        Block& mine = line_buffers_.back();
        lb->on_shift([this, &mine](int line, const sc_core::sc_time& t) {
            BlockRecord r;
            r.span = {t.value(), t.value()};
            r.op = BlockOp::ShiftRow;
            r.level = std::int8_t(level_);
            r.row = line;
            mine.records.push_back(r);
        });
        lb->on_hold_change([this, &mine](bool held, const sc_core::sc_time& t) {
            if (held) {
                BlockRecord r;
                r.span = {t.value(), t.value()};
                r.level = std::int8_t(level_);
                r.row = mine.records.empty() ? -1 : mine.records.back().row;  // the last line shifted in
                r.hold = true;
                mine.records.push_back(r);
            } else if (!mine.records.empty() && mine.records.back().hold) {  // HOLD refuses shifts meanwhile
                mine.records.back().span.end = std::max<std::uint64_t>(mine.records.back().span.start, t.value());
            }
        });
    }
    soc.bus.on_transaction([this](unsigned ini, bool read, unsigned bytes, const sc_core::sc_time& a,
                                  const sc_core::sc_time& e) { transaction(ini, read, bytes, a.value(), e.value()); });
    soc.orb.irq.on_change([this](bool l) { orb_irq_.push_back({sc_core::sc_time_stamp().value(), l}); });
    soc.camera.irq.on_change([this](bool l) { camera_irq_.push_back({sc_core::sc_time_stamp().value(), l}); });
}

void TraceRecorder::record(Block& b, const BlockCommand& c, std::uint64_t start, std::uint64_t end) {
    if (c.op == BlockOp::BeginLevel) b.level = level_ = c.level;
    if (c.op == BlockOp::BeginLevel || c.op == BlockOp::EndLevel) return;  // bookkeeping, no work
    const int level = c.op == BlockOp::ResizeLevel ? c.level : b.level;
    const bool feature = c.op == BlockOp::Describe || c.op == BlockOp::Orient;
    if (feature && !b.records.empty()) {
        BlockRecord& last = b.records.back();
        // Back to back (or side by side on parallel engines): the same hold.
        if (last.op == c.op && last.level == level && start <= last.span.end) {
            last.span.end = std::max(last.span.end, end);
            ++last.items;
            last.cycles += c.cycles;
            last.fill_last = c.count + 1;
            return;
        }
    }
    BlockRecord r;
    r.span = {start, end};
    r.op = c.op;
    r.level = std::int8_t(level);
    r.row = c.row;
    r.count = c.op == BlockOp::StoreFeatures ? c.count : 0;
    r.fill_first = c.count;
    r.fill_last = c.count + 1;
    r.cycles = c.cycles;
    b.records.push_back(r);
}

void TraceRecorder::transaction(unsigned initiator, bool read, unsigned bytes, std::uint64_t start, std::uint64_t end) {
    if (initiator >= bus_.size()) bus_.resize(initiator + 1);
    std::vector<BusRun>& runs = bus_[initiator];
    if (runs.empty() || start > runs.back().span.end) runs.push_back({{start, end}, 0, 0, 0, 0});
    BusRun& r = runs.back();
    r.span.start = std::min(r.span.start, start);
    r.span.end = std::max(r.span.end, end);
    ++r.transactions;
    ++(read ? r.reads : r.writes);
    r.bytes += bytes;
    // Responses come back out of order with several in flight: a transaction that began inside
    // the run before joins the two.
    while (runs.size() > 1 && runs[runs.size() - 2].span.end >= runs.back().span.start) {
        const BusRun b = runs.back();
        runs.pop_back();
        BusRun& a = runs.back();
        a.span.start = std::min(a.span.start, b.span.start);
        a.span.end = std::max(a.span.end, b.span.end);
        a.transactions += b.transactions;
        a.reads += b.reads;
        a.writes += b.writes;
        a.bytes += b.bytes;
    }
}

}  // namespace orbvp
