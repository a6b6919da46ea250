#include "platform/chrome_trace.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <type_traits>

namespace orbvp {
namespace {

constexpr const char* kPid = "1";  // one process: the SoC
enum Track { kCpu = 1, kAccelerator = 2, kInterrupts = 3, kBlocks = 10, kLineBuffers = 25, kBus = 30 };

// JSON text of one value of an event's args.
struct Value {
    std::string text;
    template <class T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
    Value(T v) : text(std::to_string(v)) {}
    Value(double v) {
        char b[32];
        text.assign(b, std::to_chars(b, b + sizeof b, v).ptr);  // shortest text that reads back as v
    }
    Value(const std::string& v) : text(quoted(v)) {}
    Value(const char* v) : text(quoted(v)) {}
    static std::string quoted(const std::string& v) {
        std::string q = "\"";
        for (char c : v) {
            if (c == '"' || c == '\\') q += '\\';
            if (std::uint8_t(c) < 0x20) c = ' ';
            q += c;
        }
        return q + "\"";
    }
};
using Args = std::initializer_list<std::pair<const char*, Value>>;

// The trace-event array, written to the file as it is built: an nlohmann::json document of tens
// of thousands of events cost a third of a default run to build, print and free, and a long
// run's text held in memory grew with every frame.
class Events {
public:
    Events(std::ostream& out, double tick_s) : out_(out), tick_us_(tick_s * 1e6) { out_ << "{\"traceEvents\":[\n"; }
    double us(std::uint64_t tick) const { return double(tick) * tick_us_; }
    void slice(const std::string& name, int tid, double start_us, double end_us, Args args = {}) {
        begin(name, "X", tid);
        time(",\"ts\":", start_us);
        time(",\"dur\":", std::max(0.0, end_us - start_us));
        end(args);
    }
    void slice(const std::string& name, int tid, const TraceSpan& s, Args args = {}) {
        slice(name, tid, us(s.start), us(s.end), args);
    }
    void instant(const std::string& name, double t_us, Args args = {}) {
        begin(name, "i", kInterrupts);
        time(",\"s\":\"t\",\"ts\":", t_us);
        end(args);
    }
    void track(int tid, const std::string& name) {
        begin("thread_name", "M", tid);
        end({{"name", name}});
        begin("thread_sort_index", "M", tid);
        end({{"sort_index", tid}});
    }
    void process(const std::string& name) {
        begin("process_name", "M", -1);
        end({{"name", name}});
    }
    void counter(const std::string& name, double t_us, const char* key, double v) {
        begin(name, "C", -1);
        time(",\"ts\":", t_us);
        end({{key, v}});
    }
    // Closes the file: {"traceEvents": [...], then `tail` (more members, JSON text)}.
    void finish(const std::string& tail) { out_ << "\n]," << tail << "}\n"; }

private:
    // Microseconds with the kernel's picoseconds: exact, and equal runs give equal text.
    void time(const char* key, double t_us) {
        char b[48];
        const auto r = std::to_chars(b, b + sizeof b, t_us, std::chars_format::fixed, 6);
        out_ << key;
        out_.write(b, r.ptr - b);
    }
    void begin(const std::string& name, const char* ph, int tid) {
        if (!first_) out_ << ",\n";
        first_ = false;
        out_ << "{\"name\":" << Value::quoted(name) << ",\"ph\":\"" << ph << "\",\"pid\":" << kPid;
        if (tid >= 0) out_ << ",\"tid\":" << tid;
    }
    void end(Args args) {
        out_ << ",\"args\":{";
        bool first = true;
        for (const auto& [k, v] : args) {
            out_ << (first ? "\"" : ",\"") << k << "\":" << v.text;
            first = false;
        }
        out_ << "}}";
    }

    std::ostream& out_;
    double tick_us_;
    bool first_ = true;
};

std::string command_name(const CommandRecord& c) {
    return c.command == "RESIZE" || c.command == "EXTRACT" ? c.command + " " + std::to_string(c.level) : c.command;
}

struct CommandName {
    std::string name;
    std::size_t frame;  // position in the run
};

// The ARM task's phases and the accelerator's frames with the Control Unit's commands; returns
// the name and frame of every command span of the recorder, in order (for the block tracks).
std::vector<CommandName> frame_tracks(Events& ev, const ChromeTraceInput& in) {
    std::vector<CommandName> names;
    const std::vector<TraceSpan>& spans = in.recorder.commands();
    double idle_from = 0;
    std::size_t c = 0;
    for (std::size_t i = 0; i < in.frames.size(); ++i) {
        const RecordedFrame& r = in.frames[i];
        const std::string f = "frame " + std::to_string(r.index);
        ev.slice("wait for camera", kCpu, idle_from * 1e6, r.start_s * 1e6);
        ev.slice("program + run " + f, kCpu, r.start_s * 1e6, r.result.interrupt_s * 1e6);
        ev.slice("read back " + f, kCpu, r.result.interrupt_s * 1e6, r.end_s * 1e6, {{"features", r.features}});
        ev.slice("track " + f, kCpu, r.end_s * 1e6, r.tracked_s * 1e6, {{"matches", r.tracking.matches}});
        idle_from = r.tracked_s;
        if (i >= in.timelines.size()) continue;  // ORB in software: no accelerator frame
        ev.slice(f, kAccelerator, r.start_s * 1e6, r.result.interrupt_s * 1e6,
                 {{"accelerator_cycles", r.result.cycles}, {"features", r.features}});
        ev.instant("orb interrupt (" + f + " done)", r.result.interrupt_s * 1e6);
        for (const CommandRecord& cmd : in.timelines[i].commands) {
            if (c >= spans.size()) break;
            names.push_back({command_name(cmd), i});
            ev.slice(names.back().name, kAccelerator, spans[c],
                     {{"frame", r.index}, {"start_cycle", cmd.start_cycle}, {"end_cycle", cmd.end_cycle},
                      {"bound_by", cmd.bound_by}});
            ++c;
        }
    }
    return names;
}

std::string nested_name(const BlockRecord& r, int runs) {
    switch (r.op) {
    case BlockOp::Describe: return (runs > 1 ? std::to_string(runs) + " holds (" : "hold (") + std::to_string(r.items) + " features)";
    case BlockOp::Orient: return (runs > 1 ? std::to_string(runs) + " orients (" : "orient (") + std::to_string(r.items) + " features)";
    case BlockOp::StoreFeatures: return "store " + std::to_string(r.count) + " records";
    default: return {};
    }
}

bool is_line(BlockOp op) { return op == BlockOp::DetectRow || op == BlockOp::ShiftRow; }
bool is_feature(BlockOp op) { return op == BlockOp::Describe || op == BlockOp::Orient; }

// Sorts a block's records by start and calls f(records, i, j, c) for the records [i, j) of the
// c-th Control Unit command (those that start before the next command does).
template <class F>
void per_command(const TraceRecorder::Block& b, const std::vector<TraceSpan>& commands,
                                     const std::vector<CommandName>& names, F f) {
    const auto by_start = [](const BlockRecord& x, const BlockRecord& y) { return x.span.start < y.span.start; };
    std::deque<BlockRecord> sorted;  // a copy only when the block finished records out of order
    if (!std::is_sorted(b.records.begin(), b.records.end(), by_start)) {
        sorted = b.records;
        std::stable_sort(sorted.begin(), sorted.end(), by_start);
    }
    const std::deque<BlockRecord>& recs = sorted.empty() ? b.records : sorted;
    std::size_t i = 0;
    for (std::size_t c = 0; c < commands.size() && c < names.size(); ++c) {
        const bool last = c + 1 == commands.size() || c + 1 == names.size();
        std::size_t j = i;
        while (j < recs.size() && (last || recs[j].span.start < commands[c + 1].start)) ++j;
        if (j == i) continue;
        f(recs, i, j, c);
        i = j;
    }
}

// One block's track: per Control Unit command the span the block worked in it, and inside it
// line batches, holds, bursts and stores.
void block_track(Events& ev, int tid, const TraceRecorder::Block& b, const std::vector<TraceSpan>& commands,
                 const std::vector<CommandName>& names, std::vector<std::pair<double, int>>& fill) {
    per_command(b, commands, names, [&](const std::deque<BlockRecord>& recs, std::size_t i, std::size_t j, std::size_t c) {
        TraceSpan whole{recs[i].span.start, recs[i].span.end};
        std::uint64_t cycles = 0;
        for (std::size_t k = i; k < j; ++k) {
            whole.start = std::min(whole.start, recs[k].span.start);
            whole.end = std::max(whole.end, recs[k].span.end);
            cycles += recs[k].cycles;
        }
        ev.slice(names[c].name, tid, whole, {{"busy_cycles", cycles}});
        const bool detailed = names[c].frame < std::size_t(kDetailedFrames);
        for (std::size_t k = i; k < j;) {
            const BlockRecord& r = recs[k];
            if (is_line(r.op)) {  // a batch: lines of one level in the same kLinesPerBatch block
                std::size_t e = k + 1;
                while (e < j && recs[e].op == r.op && recs[e].level == r.level &&
                       recs[e].row / kLinesPerBatch == r.row / kLinesPerBatch)
                    ++e;
                TraceSpan s = r.span;
                std::uint64_t cyc = 0;
                for (std::size_t m = k; m < e; ++m) {
                    s.end = std::max(s.end, recs[m].span.end);
                    cyc += recs[m].cycles;
                }
                ev.slice("lines " + std::to_string(r.row) + "-" + std::to_string(recs[e - 1].row), tid, s,
                         {{"level", r.level}, {"lines", e - k}, {"busy_cycles", cyc}});
                k = e;
                continue;
            }
            if (is_feature(r.op)) {  // a hold or burst, or kFeatureRunsPerSlice of them beyond the detailed frames
                std::size_t e = k + 1;
                BlockRecord sum = r;
                while (!detailed && e < j && recs[e].op == r.op && e - k < std::size_t(kFeatureRunsPerSlice)) {
                    sum.span.end = std::max(sum.span.end, recs[e].span.end);
                    sum.items += recs[e].items;
                    sum.cycles += recs[e].cycles;
                    ++e;
                }
                ev.slice(nested_name(sum, int(e - k)), tid, sum.span,
                         {{"level", r.level}, {"features", sum.items}, {"busy_cycles", sum.cycles}});
                if (detailed && r.op == BlockOp::Describe) {
                    fill.push_back({ev.us(r.span.start), r.fill_first});
                    fill.push_back({ev.us(r.span.end), r.fill_last});
                }
                k = e;
                continue;
            }
            if (r.op == BlockOp::StoreFeatures) {
                ev.slice(nested_name(r, 1), tid, r.span, {{"records", r.count}, {"busy_cycles", r.cycles}});
                if (detailed) fill.push_back({ev.us(r.span.start), 0});
                else {  // a sawtooth through the stores: full at each store's start, empty at its end
                    fill.push_back({ev.us(r.span.start), r.count});
                    fill.push_back({ev.us(r.span.end), 0});
                }
            }
            ++k;
        }
    });
}

// A line buffer's track: per command the span of its shifts and holds; inside it its shifts in
// batches of kLinesPerBatch lines of a level (from the first shift to the last: a shift takes
// no time of its own) and, inside each batch, its holds (HOLD set while the descriptor works on
// the row at LB3's centre) as one slice from the first one's start to the last one's end with
// their count and held time (each hold is on the descriptor's track). A hold lies between two
// shifts; those after a level's last shift are the batch's too. Beyond the first
// kDetailedFrames frames only the command's slice, with its shifts, holds and held time.
void line_buffer_track(Events& ev, int tid, const TraceRecorder::Block& b, const std::vector<TraceSpan>& commands,
                       const std::vector<CommandName>& names) {
    per_command(b, commands, names, [&](const std::deque<BlockRecord>& recs, std::size_t i, std::size_t j, std::size_t c) {
        TraceSpan whole = recs[i].span;
        int shifts = 0, holds = 0;
        std::uint64_t held_ticks = 0;
        for (std::size_t k = i; k < j; ++k) {
            whole.start = std::min(whole.start, recs[k].span.start);
            whole.end = std::max(whole.end, recs[k].span.end);
            ++(recs[k].hold ? holds : shifts);
            if (recs[k].hold) held_ticks += recs[k].span.end - recs[k].span.start;
        }
        ev.slice(names[c].name, tid, whole, {{"shifts", shifts}, {"holds", holds}, {"held_us", ev.us(held_ticks)}});
        if (names[c].frame >= std::size_t(kDetailedFrames)) return;  // the batches repeat detection's and the Gaussian's
        for (std::size_t k = i; k < j;) {
            std::size_t e = k + 1;
            while (e < j && (recs[e].hold || (recs[e].level == recs[k].level && recs[e].row / kLinesPerBatch == recs[k].row / kLinesPerBatch))) ++e;
            TraceSpan lines_span{~std::uint64_t(0), 0}, held_span = lines_span;
            int lines = 0, held = 0, first_row = 0, last_row = 0;
            std::uint64_t held_ticks = 0;
            for (std::size_t m = k; m < e; ++m) {
                const BlockRecord& r = recs[m];
                TraceSpan& s = r.hold ? held_span : lines_span;
                s.start = std::min(s.start, r.span.start);
                s.end = std::max(s.end, r.span.end);
                if (r.hold) {
                    ++held;
                    held_ticks += r.span.end - r.span.start;
                } else {
                    if (!lines++) first_row = r.row;
                    last_row = r.row;
                }
            }
            if (lines) {
                lines_span.end = std::max(lines_span.end, held_span.end);  // the holds nest inside
                ev.slice("lines " + std::to_string(first_row) + "-" + std::to_string(last_row), tid, lines_span,
                         {{"level", recs[k].level}, {"lines", lines}, {"holds", held}});
            }
            if (held)
                ev.slice(std::to_string(held) + (held > 1 ? " holds" : " hold"), tid, held_span,
                         {{"level", recs[k].level}, {"holds", held}, {"held_us", ev.us(held_ticks)}});
            k = e;
        }
    });
}

void bus_tracks(Events& ev, const TraceRecorder& rec) {
    for (std::size_t p = 0; p < rec.bus().size(); ++p) {
        const std::string who = p < rec.initiators().size() ? rec.initiators()[p] : "initiator " + std::to_string(p);
        ev.track(kBus + int(p), "bus: " + who);
        for (const BusRun& r : rec.bus()[p]) {
            const std::string name = r.transactions == 1 ? std::string(r.reads ? "read " : "write ") + std::to_string(r.bytes) + " B"
                                                         : std::to_string(r.transactions) + " transactions";
            ev.slice(name, kBus + int(p), r.span,
                     {{"transactions", r.transactions}, {"reads", r.reads}, {"writes", r.writes}, {"bytes", r.bytes}});
        }
    }
}

// power.csv's total per window, a sample where it changes by more than power.csv's 6 digits
// show (idle windows differ only by rounding), and the last window.
void power_counter(Events& ev, const PowerTrace::Windows& power) {
    double shown = 0;
    for (std::size_t k = 0, n = power.count(); k < n; ++k) {
        const double w = power.total(k);
        if (k == 0 || k + 1 == n || std::abs(w - shown) > 1e-6 * std::abs(shown)) {
            ev.counter("power_w", power.start_ms(k) * 1e3, "total_w", w);
            shown = w;
        }
    }
}

}  // namespace

void chrome_trace(std::ostream& out, const ChromeTraceInput& in) {
    const TraceRecorder& rec = in.recorder;
    Events ev(out, rec.tick_s());
    ev.process("orbvp SoC");
    ev.track(kCpu, "cpu0 (ARM task)");
    ev.track(kAccelerator, "orb accelerator");
    ev.track(kInterrupts, "interrupts");
    for (int i = 0; i < in.camera_frames; ++i) ev.instant("camera frame " + std::to_string(i) + " due", i / in.camera_fps * 1e6);
    const std::vector<CommandName> names = frame_tracks(ev, in);
    std::vector<std::pair<double, int>> fill;
    for (std::size_t b = 0; b < rec.blocks().size(); ++b) {
        ev.track(kBlocks + int(b), rec.blocks()[b].name);
        block_track(ev, kBlocks + int(b), rec.blocks()[b], rec.commands(), names, fill);
    }
    for (std::size_t b = 0; b < rec.line_buffers().size(); ++b) {
        ev.track(kLineBuffers + int(b), rec.line_buffers()[b].name);
        line_buffer_track(ev, kLineBuffers + int(b), rec.line_buffers()[b], rec.commands(), names);
    }
    bus_tracks(ev, rec);
    power_counter(ev, in.power);
    std::stable_sort(fill.begin(), fill.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [t, n] : fill) ev.counter("output_buffer_fill", t, "records", n);
    const nlohmann::json other = {{"source", "orbvp run"}, {"time", "simulated microseconds"},
                                  {"lines_per_batch", kLinesPerBatch}, {"detailed_frames", kDetailedFrames},
                                  {"feature_runs_per_slice", kFeatureRunsPerSlice}};
    ev.finish("\"displayTimeUnit\":\"ms\",\"otherData\":" + other.dump());
}

}  // namespace orbvp
