#include "platform/trace/timeline_plot.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "platform/host/gnuplot.hpp"

namespace orbvp {
namespace {

// Distinct colours for the commands (gnuplot's default cycle repeats after 8).
const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

struct Box {
    double lo_ms, hi_ms;
    int row;
    int colour;  // 1-based linetype
};

template <class... A>
std::string fmt(const char* f, A... a) {
    char s[256];
    std::snprintf(s, sizeof s, f, a...);
    return s;
}

}  // namespace

std::optional<std::string> timeline_gnuplot_script(const std::vector<RecordedFrame>& frames,
                                                   const std::vector<FrameTimeline>& timelines,
                                                   const TraceRecorder& rec, std::size_t frame,
                                                   const std::string& png_name) {
    if (frame >= frames.size() || frame >= timelines.size()) return std::nullopt;
    std::size_t first = 0;  // the frame's first command span
    for (std::size_t i = 0; i < frame; ++i) first += timelines[i].commands.size();
    const std::size_t n = timelines[frame].commands.size();
    if (n == 0 || first + n > rec.commands().size()) return std::nullopt;
    const sw::FrameReport& r = frames[frame];
    const double t0 = r.start_s;
    auto ms = [&](std::uint64_t tick) { return (double(tick) * rec.tick_s() - t0) * 1e3; };
    const std::uint64_t lo = rec.commands()[first].start, hi = rec.commands()[first + n - 1].end;
    // The command (1-based colour) a time belongs to: the last one started by then.
    auto command_of = [&](std::uint64_t t) {
        int c = 1;
        for (std::size_t k = 1; k < n; ++k)
            if (rec.commands()[first + k].start <= t) c = int(k) + 1;
        return c;
    };

    std::vector<std::string> rows = {"cpu0 (ARM task)", "Control Unit"};
    std::vector<Box> boxes;
    boxes.push_back({0, (r.result.interrupt_s - t0) * 1e3, 0, 9});  // program + run (grey)
    boxes.push_back({(r.result.interrupt_s - t0) * 1e3, (r.end_s - t0) * 1e3, 0, 10});
    boxes.push_back({(r.end_s - t0) * 1e3, (r.tracked_s - t0) * 1e3, 0, 11});
    for (std::size_t k = 0; k < n; ++k)
        boxes.push_back({ms(rec.commands()[first + k].start), ms(rec.commands()[first + k].end), 1, int(k % 8) + 1});
    // Each block's busy time in the frame, back-to-back commands merged.
    auto busy_row = [&](const std::string& name, std::vector<TraceSpan> spans) {
        std::sort(spans.begin(), spans.end(), [](const TraceSpan& a, const TraceSpan& b) { return a.start < b.start; });
        const int row = int(rows.size());
        rows.push_back(name);
        for (std::size_t i = 0; i < spans.size();) {
            TraceSpan u = spans[i++];
            while (i < spans.size() && spans[i].start <= u.end && command_of(spans[i].start) == command_of(u.start))
                u.end = std::max(u.end, spans[i++].end);
            boxes.push_back({ms(u.start), ms(u.end), row, (command_of(u.start) - 1) % 8 + 1});
        }
    };
    // The frame's spans of a block's or line buffer's records (of its holds alone: `holds`).
    auto frame_spans = [&](const TraceRecorder::Block& b, bool holds) {
        std::vector<TraceSpan> spans;
        for (const BlockRecord& x : b.records)
            if ((!holds || x.hold) && x.span.start >= lo && x.span.start <= hi) spans.push_back(x.span);
        return spans;
    };
    for (const TraceRecorder::Block& b : rec.blocks()) busy_row(b.name, frame_spans(b, false));
    // A line buffer held (HOLD set while a block works on its window) is where the stream waits.
    for (const TraceRecorder::Block& b : rec.line_buffers())
        if (std::vector<TraceSpan> holds = frame_spans(b, true); !holds.empty()) {
            std::string name = b.name;  // the paper's LB1, LB2, LB3
            std::transform(name.begin(), name.end(), name.begin(),
                           [](unsigned char ch) { return char(std::toupper(ch)); });
            busy_row(name + " held", std::move(holds));
        }
    for (std::size_t p = 0; p < rec.bus().size(); ++p) {
        std::vector<TraceSpan> spans;
        for (const BusRun& x : rec.bus()[p])
            if (x.span.end >= rec.commands()[first].start && x.span.start <= hi) spans.push_back(x.span);
        if (!spans.empty()) busy_row("bus: " + rec.initiators()[p], std::move(spans));
    }

    const int nrows = int(rows.size());
    std::string gp = "set terminal pngcairo size 1200," + std::to_string(140 + 34 * nrows) + "\nset output '" +
                     gnuplot_text(png_name) + "'\nset termoption noenhanced\n";
    gp += fmt("set title 'Frame %d on the accelerator: START to interrupt %.3f ms (blocks coloured by command)'\n",
              r.index, r.latency_s() * 1e3);
    gp +=
        "set xlabel 'time from START (ms)'\nset grid xtics\nset style fill solid 0.9 noborder\nset key outside right "
        "top\n";
    const double x_max_ms = std::max((r.tracked_s - t0) * 1e3, ms(hi)) * 1.01;
    // A box is at least a pixel wide (the plot is about 800 of the picture's 1200): a register
    // poll or one feature's orientation would otherwise leave its row blank.
    const double min_ms = x_max_ms / 800;
    gp += fmt("set xrange [0:%.6f]\nset yrange [%d.5:-0.5]\nset ytics (", x_max_ms, nrows - 1);
    for (int i = 0; i < nrows; ++i) gp += (i ? ", '" : "'") + gnuplot_text(rows[i]) + "' " + std::to_string(i);
    gp += ")\n";
    for (int k = 0; k < 8; ++k) gp += "set linetype " + std::to_string(k + 1) + " lc rgb '" + kColours[k] + "'\n";
    gp += "set linetype 9 lc rgb '#bbbbbb'\nset linetype 10 lc rgb '#17becf'\nset linetype 11 lc rgb '#bcbd22'\n";
    gp += "$boxes << EOD\n";
    for (const Box& b : boxes)
        gp += fmt("%.6f %.6f %d %d\n", b.lo_ms, std::max(b.hi_ms, b.lo_ms + min_ms), b.row, b.colour);
    gp += "EOD\nplot $boxes using (($1+$2)/2):3:(($2-$1)/2):(0.38):4 with boxxyerror lc variable notitle";
    for (std::size_t k = 0; k < n && k < 8; ++k) {
        const CommandRecord& c = timelines[frame].commands[k];
        const std::string name = c.command == "RESIZE" || c.command == "EXTRACT" || c.command == "DRIVER"
                                     ? c.command + " " + std::to_string(c.level)
                                     : c.command;
        gp += ", NaN with boxes lc " + std::to_string(k + 1) + " title '" + gnuplot_text(name) + "'";
    }
    gp +=
        ", NaN with boxes lc 9 title 'program + run', NaN with boxes lc 10 title 'read back', NaN with boxes lc 11 "
        "title 'track'\n";
    return gp;
}

}  // namespace orbvp
