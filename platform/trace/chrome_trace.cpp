#include "platform/trace/chrome_trace.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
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

// The trace-event array, written to the file as it is built (a long run's events never all sit
// in memory), through a buffer written out every 64 KB rather than a stream insertion per field.
// flush() before anything else writes to the stream.
class Events {
public:
    // The file's head opens the array; a section of it continues one.
    Events(std::ostream& out, double tick_s, bool head) : out_(out), tick_us_(tick_s * 1e6), first_(head) {
        if (head) buf_ = "{\"traceEvents\":[\n";
    }
    void flush() {
        out_.write(buf_.data(), std::streamsize(buf_.size()));
        buf_.clear();
    }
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
    void finish(const std::string& tail) {
        buf_ += "\n],";
        buf_ += tail;
        buf_ += "}\n";
        flush();
    }

private:
    // Microseconds with the kernel's picoseconds: exact, and equal runs give equal text.
    void time(const char* key, double t_us) {
        char b[48];
        const auto r = std::to_chars(b, b + sizeof b, t_us, std::chars_format::fixed, 6);
        buf_ += key;
        buf_.append(b, r.ptr);
    }
    void begin(const std::string& name, const char* ph, int tid) {
        if (!first_) buf_ += ",\n";
        first_ = false;
        buf_ += "{\"name\":";
        buf_ += Value::quoted(name);
        buf_ += ",\"ph\":\"";
        buf_ += ph;
        buf_ += "\",\"pid\":";
        buf_ += kPid;
        if (tid >= 0) {
            char b[16];
            buf_ += ",\"tid\":";
            buf_.append(b, std::to_chars(b, b + sizeof b, tid).ptr);
        }
    }
    void end(Args args) {
        buf_ += ",\"args\":{";
        bool first = true;
        for (const auto& [k, v] : args) {
            buf_ += first ? "\"" : ",\"";
            buf_ += k;
            buf_ += "\":";
            buf_ += v.text;
            first = false;
        }
        buf_ += "}}";
        if (buf_.size() >= kFlushBytes) flush();
    }

    static constexpr std::size_t kFlushBytes = 1 << 16;
    std::ostream& out_;
    std::string buf_;
    double tick_us_;
    bool first_;
};

std::string command_name(const CommandRecord& c) {
    return c.command == "RESIZE" || c.command == "EXTRACT" || c.command == "DRIVER"
               ? c.command + " " + std::to_string(c.level)
               : c.command;
}

std::string nested_name(const BlockRecord& r, int runs) {
    switch (r.op) {
    case BlockOp::Describe:
        return (runs > 1 ? std::to_string(runs) + " holds (" : "hold (") + std::to_string(r.items) + " features)";
    case BlockOp::Orient:
        return (runs > 1 ? std::to_string(runs) + " orients (" : "orient (") + std::to_string(r.items) + " features)";
    case BlockOp::StoreFeatures: return "store " + std::to_string(r.count) + " records";
    case BlockOp::SelectFeatures: return "select features";
    default: return {};
    }
}

bool is_line(BlockOp op) { return op == BlockOp::DetectRow || op == BlockOp::ShiftRow; }
bool is_feature(BlockOp op) { return op == BlockOp::Describe || op == BlockOp::Orient; }

using Records = std::deque<BlockRecord>;

// One command of a block's track: the span the block worked in it, and inside it line batches,
// holds, bursts and stores; `fill` gets the Output Buffer's fill (time, records).
template <class Fill>
void block_command(Events& ev, int tid, const Records& recs, std::size_t i, std::size_t j, const std::string& name,
                   bool detailed, Fill fill) {
    TraceSpan whole{recs[i].span.start, recs[i].span.end};
    std::uint64_t cycles = 0;
    for (std::size_t k = i; k < j; ++k) {
        whole.start = std::min(whole.start, recs[k].span.start);
        whole.end = std::max(whole.end, recs[k].span.end);
        cycles += recs[k].cycles;
    }
    ev.slice(name, tid, whole, {{"busy_cycles", cycles}});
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
                fill(ev.us(r.span.start), r.fill_first);
                fill(ev.us(r.span.end), r.fill_last);
            }
            k = e;
            continue;
        }
        if (r.op == BlockOp::StoreFeatures) {
            ev.slice(nested_name(r, 1), tid, r.span, {{"records", r.count}, {"busy_cycles", r.cycles}});
            if (detailed) fill(ev.us(r.span.start), 0);
            else {  // a sawtooth through the stores: full at each store's start, empty at its end
                fill(ev.us(r.span.start), r.count);
                fill(ev.us(r.span.end), 0);
            }
        }
        ++k;
    }
}

// One command of a line buffer's track: the span of its shifts and holds; inside it its shifts
// in batches of kLinesPerBatch lines of a level (from the first shift to the last: a shift takes
// no time of its own) and, inside each batch, its holds (HOLD set while the descriptor works on
// the row at LB3's centre) as one slice from the first one's start to the last one's end with
// their count and held time (each hold is on the descriptor's track). A hold lies between two
// shifts; those after a level's last shift are the batch's too. Beyond the first
// kDetailedFrames frames only the command's slice, with its shifts, holds and held time.
void line_buffer_command(Events& ev, int tid, const Records& recs, std::size_t i, std::size_t j,
                         const std::string& name, bool detailed) {
    TraceSpan whole = recs[i].span;
    int shifts = 0, holds = 0;
    std::uint64_t held_ticks = 0;
    for (std::size_t k = i; k < j; ++k) {
        whole.start = std::min(whole.start, recs[k].span.start);
        whole.end = std::max(whole.end, recs[k].span.end);
        ++(recs[k].hold ? holds : shifts);
        if (recs[k].hold) held_ticks += recs[k].span.end - recs[k].span.start;
    }
    ev.slice(name, tid, whole, {{"shifts", shifts}, {"holds", holds}, {"held_us", ev.us(held_ticks)}});
    if (!detailed) return;  // the batches repeat detection's and the Gaussian's
    for (std::size_t k = i; k < j;) {
        std::size_t e = k + 1;
        while (e < j && (recs[e].hold || (recs[e].level == recs[k].level &&
                                          recs[e].row / kLinesPerBatch == recs[k].row / kLinesPerBatch)))
            ++e;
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
}

}  // namespace

struct ChromeTrace::Section {
    std::string path;
    std::ofstream file;
    Events ev;
    Section(std::string p, double tick_s, bool head)
        : path(std::move(p)), file(path, std::ios::binary), ev(file, tick_s, head) {
        if (!file) throw std::runtime_error(path + ": cannot write");
    }
};

// A block's or line buffer's records taken but not yet written (their command is not complete),
// and the next command span to write.
struct ChromeTrace::Track {
    Records pending;
    std::size_t command = 0;
};

ChromeTrace::ChromeTrace(const std::string& path, const TraceRecorder& rec, double camera_fps, int camera_frames)
    : path_(path),
      rec_(rec),
      main_(std::make_unique<Section>(path, rec.tick_s(), true)),
      tracks_(rec.blocks().size() + rec.line_buffers().size()) {
    Events& ev = main_->ev;
    ev.process("orbvp SoC");
    ev.track(kCpu, "cpu0 (ARM task)");
    ev.track(kAccelerator, "orb accelerator");
    ev.track(kInterrupts, "interrupts");
    for (int i = 0; i < camera_frames; ++i)
        ev.instant("camera frame " + std::to_string(i) + " due", i / camera_fps * 1e6);
    for (std::size_t b = 0; b < rec.blocks().size(); ++b) section(b).ev.track(kBlocks + int(b), rec.blocks()[b].name);
    for (std::size_t b = 0; b < rec.line_buffers().size(); ++b)
        section(rec.blocks().size() + b).ev.track(kLineBuffers + int(b), rec.line_buffers()[b].name);
    section(tracks_.size());  // the fill counter's
}

ChromeTrace::~ChromeTrace() {
    for (auto& s : sections_) {
        if (!s) continue;
        s->file.close();
        std::error_code ec;
        std::filesystem::remove(s->path, ec);
    }
}

ChromeTrace::Section& ChromeTrace::section(std::size_t i) {
    if (i >= sections_.size()) sections_.resize(i + 1);
    if (!sections_[i]) sections_[i] = std::make_unique<Section>(path_ + "." + std::to_string(i), rec_.tick_s(), false);
    return *sections_[i];
}

ChromeTrace::Section& ChromeTrace::bus_section(std::size_t p) {
    const std::size_t i = tracks_.size() + 2 + p;
    if (i < sections_.size() && sections_[i]) return *sections_[i];
    Section& s = section(i);
    s.ev.track(kBus + int(p),
               "bus: " + (p < rec_.initiators().size() ? rec_.initiators()[p] : "initiator " + std::to_string(p)));
    return s;
}

// The ARM task's phases and the accelerator's frames with the Control Unit's commands, frame by
// frame up to `end`; names the command spans for the block tracks.
void ChromeTrace::frames_until(std::size_t end, bool all, const std::vector<RecordedFrame>& frames,
                               const std::vector<FrameTimeline>& timelines) {
    Events& ev = main_->ev;
    const std::vector<TraceSpan>& spans = rec_.commands();
    for (; frame_ < end && frame_ < frames.size(); ++frame_) {
        // During the run a frame waits for all its command spans (at the end, as many as there are).
        if (!all && frame_ < timelines.size() && span_ + timelines[frame_].commands.size() > spans.size()) return;
        const RecordedFrame& r = frames[frame_];
        const std::string f = "frame " + std::to_string(r.index);
        ev.slice("wait for camera", kCpu, idle_from_ * 1e6, r.start_s * 1e6);
        ev.slice("program + run " + f, kCpu, r.start_s * 1e6, r.result.interrupt_s * 1e6);
        ev.slice("read back " + f, kCpu, r.result.interrupt_s * 1e6, r.end_s * 1e6, {{"features", r.features}});
        ev.slice("track " + f, kCpu, r.end_s * 1e6, r.tracked_s * 1e6, {{"matches", r.tracking.matches}});
        idle_from_ = r.tracked_s;
        if (frame_ >= timelines.size()) continue;  // ORB in software: no accelerator frame
        ev.slice(f, kAccelerator, r.start_s * 1e6, r.result.interrupt_s * 1e6,
                 {{"accelerator_cycles", r.result.cycles}, {"features", r.features}});
        ev.instant("orb interrupt (" + f + " done)", r.result.interrupt_s * 1e6);
        for (const CommandRecord& cmd : timelines[frame_].commands) {
            if (span_ >= spans.size()) break;
            names_.push_back({command_name(cmd), frame_});
            ev.slice(names_.back().name, kAccelerator, spans[span_],
                     {{"frame", r.index},
                      {"start_cycle", cmd.start_cycle},
                      {"end_cycle", cmd.end_cycle},
                      {"bound_by", cmd.bound_by}});
            ++span_;
        }
    }
}

// The blocks' and line buffers' records of `batch`, command by command: the records of a
// command are those that start before the next command does, so a command is written once the
// next one started by batch.until (all its records are taken), or at the end.
void ChromeTrace::tracks(const TraceBatch& batch) {
    const std::vector<TraceSpan>& commands = rec_.commands();
    const std::size_t blocks = rec_.blocks().size(), named = names_base_ + names_.size();
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
        Track& track = tracks_[t];
        const bool lb = t >= blocks;
        const std::vector<BlockRecord>& taken = lb ? batch.line_buffers.at(t - blocks) : batch.blocks.at(t);
        track.pending.insert(track.pending.end(), taken.begin(), taken.end());
        Events& ev = section(t).ev;
        const int tid = lb ? kLineBuffers + int(t - blocks) : kBlocks + int(t);
        for (; track.command < commands.size() && track.command < named; ++track.command) {
            const std::size_t c = track.command;
            const bool last = c + 1 == commands.size() || c + 1 == named;
            if (!batch.last && (last || commands[c + 1].start > batch.until)) break;  // its records may still come
            std::size_t j = 0;
            while (j < track.pending.size() && (last || track.pending[j].span.start < commands[c + 1].start)) ++j;
            if (j == 0) continue;
            const CommandName& name = names_[c - names_base_];
            const bool detailed = name.frame < std::size_t(kDetailedFrames);
            if (lb) line_buffer_command(ev, tid, track.pending, 0, j, name.name, detailed);
            else
                block_command(ev, tid, track.pending, 0, j, name.name, detailed, [&](double t_us, int records) {
                    fill_.push_back({t_us, t, records});
                });
            track.pending.erase(track.pending.begin(), track.pending.begin() + std::ptrdiff_t(j));
        }
        if (batch.last) track.pending.clear();  // beyond the last command (the original dropped them too)
    }
    std::size_t needed = named;  // the names every track has passed are done with
    for (const Track& track : tracks_) needed = std::min(needed, track.command);
    for (; names_base_ < needed; ++names_base_) names_.pop_front();
    for (std::size_t p = 0; p < batch.bus.size(); ++p) {
        Section& s = bus_section(p);
        for (const BusRun& r : batch.bus[p]) {
            const std::string name = r.transactions == 1
                                         ? std::string(r.reads ? "read " : "write ") + std::to_string(r.bytes) + " B"
                                         : std::to_string(r.transactions) + " transactions";
            s.ev.slice(
                name, kBus + int(p), r.span,
                {{"transactions", r.transactions}, {"reads", r.reads}, {"writes", r.writes}, {"bytes", r.bytes}});
        }
    }
}

// The Output Buffer's fill in time order (at one time, in block order, then as written), up to
// t_us: nothing written later comes before it.
void ChromeTrace::fill_until(double t_us) {
    std::stable_sort(fill_.begin(), fill_.end(), [](const Fill& a, const Fill& b) {
        return a.t_us < b.t_us || (a.t_us == b.t_us && a.block < b.block);
    });
    Events& ev = section(tracks_.size()).ev;
    std::size_t n = 0;
    for (; n < fill_.size() && fill_[n].t_us < t_us; ++n)
        ev.counter("output_buffer_fill", fill_[n].t_us, "records", fill_[n].records);
    fill_.erase(fill_.begin(), fill_.begin() + std::ptrdiff_t(n));
}

void ChromeTrace::add(const TraceBatch& batch, const std::vector<RecordedFrame>& frames,
                      const std::vector<FrameTimeline>& timelines) {
    if (!frames.empty()) frames_until(frames.size() - 1, false, frames, timelines);
    tracks(batch);
    // Fill comes from records starting at batch.until or later, or from those still pending.
    std::uint64_t from = batch.until;
    for (std::size_t t = 0; t < rec_.blocks().size(); ++t)
        if (!tracks_[t].pending.empty()) from = std::min(from, tracks_[t].pending.front().span.start);
    fill_until(main_->ev.us(from));
}

void ChromeTrace::power(double start_ms, double total_w, bool first_or_last) {
    if (first_or_last ||
        std::abs(total_w - power_shown_) > 1e-6 * std::abs(power_shown_)) {  // idle windows differ only by rounding
        section(tracks_.size() + 1).ev.counter("power_w", start_ms * 1e3, "total_w", total_w);
        power_shown_ = total_w;
    }
}

void ChromeTrace::finish(const TraceBatch& last, const std::vector<RecordedFrame>& frames,
                         const std::vector<FrameTimeline>& timelines) {
    frames_until(frames.size(), true, frames, timelines);
    tracks(last);
    fill_until(std::numeric_limits<double>::infinity());
    for (std::size_t p = 0; p < rec_.bus().size(); ++p) bus_section(p);  // an initiator with no run has its track too
    std::ofstream& out = main_->file;
    main_->ev.flush();
    auto append = [&](std::size_t i) {
        if (i >= sections_.size() || !sections_[i]) return;
        Section& s = *sections_[i];
        s.ev.flush();
        s.file.close();
        if (!s.file) throw std::runtime_error(s.path + ": cannot write");
        {
            std::ifstream in(s.path, std::ios::binary);
            if (in.peek() != std::ifstream::traits_type::eof()) out << in.rdbuf();
        }
        std::filesystem::remove(s.path);
        sections_[i].reset();
    };
    // The blocks and line buffers, the bus initiators, the power counter, the fill counter.
    for (std::size_t i = 0; i < tracks_.size(); ++i) append(i);
    for (std::size_t i = tracks_.size() + 2; i < sections_.size(); ++i) append(i);
    append(tracks_.size() + 1);
    append(tracks_.size());
    const nlohmann::json other = {{"source", "orbvp run"},
                                  {"time", "simulated microseconds"},
                                  {"lines_per_batch", kLinesPerBatch},
                                  {"detailed_frames", kDetailedFrames},
                                  {"feature_runs_per_slice", kFeatureRunsPerSlice}};
    main_->ev.finish("\"displayTimeUnit\":\"ms\",\"otherData\":" + other.dump());
    out.close();
    if (!out) throw std::runtime_error(path_ + ": cannot write");
}

}  // namespace orbvp
