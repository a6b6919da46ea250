#include "platform/trace/trace_recorder.hpp"

#include <algorithm>

#include "platform/soc/soc.hpp"

namespace orbvp {

TraceRecorder::TraceRecorder(Soc& soc)
    : bus_(Soc::initiator_names().size()),
      initiators_(Soc::initiator_names()),
      tick_s_(sc_core::sc_get_time_resolution().to_seconds()),
      modules_{soc.orb.name(), soc.camera.name(), soc.bus.name()} {
    const std::vector<AcceleratorBlock*> blocks = soc.orb.blocks();
    blocks_.reserve(blocks.size());  // the observers keep references into it
    for (AcceleratorBlock* b : blocks) {
        blocks_.push_back({b->basename(), b->name(), {}});
        Block& mine = blocks_.back();
        b->on_command_done([this, &mine](const BlockCommand& c, const sc_core::sc_time& a, const sc_core::sc_time& e) {
            record(mine, c, a.value(), e.value());
        });
    }
    line_buffers_.reserve(3);
    for (LineBufferModule* lb : {&soc.orb.lb1, &soc.orb.lb2, soc.orb.lb3.get()}) {
        if (!lb) continue;
        line_buffers_.push_back({lb->basename(), lb->name(), {}});
        Block& mine = line_buffers_.back();
        lb->on_shift([this, &mine](int line, const sc_core::sc_time& t) {
            late_ = late_ || t.value() < taken_until_;
            BlockRecord r;
            r.span = {t.value(), t.value()};
            r.op = BlockOp::ShiftRow;
            r.level = std::int8_t(level_);
            r.row = mine.last_row = line;
            mine.records.push_back(r);
        });
        lb->on_hold_change([this, &mine](bool held, const sc_core::sc_time& t) {
            if (held) {
                late_ = late_ || t.value() < taken_until_;
                BlockRecord r;
                r.span = {t.value(), t.value()};
                r.level = std::int8_t(level_);
                r.row = mine.last_row;  // the last line shifted in
                r.hold = true;
                mine.records.push_back(r);
            } else if (mine.held) {  // HOLD refuses shifts meanwhile: the hold is the last record
                mine.records.back().span.end = std::max<std::uint64_t>(mine.records.back().span.start, t.value());
            }
            mine.held = held;
        });
    }
    bus_taken_end_.assign(bus_.size(), 0);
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
    // Before what was taken, or where it would have joined the last feature run taken.
    late_ = late_ || start < taken_until_ || (feature && b.records.empty() && start <= b.taken_end && b.taken_end);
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
    if (initiator >= bus_.size()) {
        bus_.resize(initiator + 1);
        bus_taken_end_.resize(initiator + 1, 0);
    }
    std::vector<BusRun>& runs = bus_[initiator];
    late_ = late_ || start < taken_until_ ||
            (runs.empty() && bus_taken_end_[initiator] && start <= bus_taken_end_[initiator]);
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

TraceBatch TraceRecorder::take(std::uint64_t until) { return take(until, false); }
TraceBatch TraceRecorder::take_all() { return take(~std::uint64_t(0), true); }

TraceBatch TraceRecorder::take(std::uint64_t until, bool last) {
    const std::uint64_t promised = until;
    for (const Block& lb : line_buffers_)
        if (lb.held) until = std::min(until, lb.records.back().span.start);
    until = std::max(until, taken_until_);  // never back before what was taken (only a late record could ask it)
    TraceBatch batch;
    batch.until = until;
    batch.last = last;
    // Those starting before `until`, stably sorted by start; the rest keep their order.
    auto take_records = [&](std::vector<Block>& blocks, std::vector<std::vector<BlockRecord>>& out) {
        for (Block& b : blocks) {
            std::vector<BlockRecord>& taken = out.emplace_back();
            std::deque<BlockRecord> rest;
            for (const BlockRecord& r : b.records) {
                if (r.span.start < until) taken.push_back(r);
                else rest.push_back(r);
            }
            b.records.swap(rest);
            std::stable_sort(taken.begin(), taken.end(),
                             [](const BlockRecord& x, const BlockRecord& y) { return x.span.start < y.span.start; });
            for (const BlockRecord& r : taken) b.taken_end = std::max(b.taken_end, r.span.end);
        }
    };
    take_records(blocks_, batch.blocks);
    take_records(line_buffers_, batch.line_buffers);
    // The runs that end before `promised` (in start order, disjoint: a prefix); the next one may
    // still grow, its start cannot move.
    for (std::size_t p = 0; p < bus_.size(); ++p) {
        std::vector<BusRun>& runs = bus_[p];
        std::size_t n = 0;
        while (n < runs.size() && runs[n].span.end < promised)
            bus_taken_end_[p] = std::max(bus_taken_end_[p], runs[n++].span.end);
        batch.bus.emplace_back(runs.begin(), runs.begin() + std::ptrdiff_t(n));
        batch.bus_open.push_back(n < runs.size() && runs[n].span.start < until ? runs[n].span.start
                                                                               : TraceBatch::kNone);
        runs.erase(runs.begin(), runs.begin() + std::ptrdiff_t(n));
    }
    taken_until_ = std::max(taken_until_, until);
    return batch;
}

}  // namespace orbvp
