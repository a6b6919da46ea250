#include "platform/power/power_trace.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "platform/host/gnuplot.hpp"

namespace orbvp {

PowerTrace::PowerTrace(const Soc& soc, const PowerModel& power, double window_s, std::string scratch)
    : soc_(soc),
      power_(power),
      window_s_(window_s),
      scratch_(std::move(scratch)),
      settled_(scratch_, std::ios::binary),
      last_(capture_activity(soc)) {
    if (!settled_) throw std::runtime_error(scratch_ + ": cannot write");
    for (std::size_t i = 0; i < last_.size(); ++i) {
        if (last_[i].name == "ddr") ddr_index_ = i;
        else blocks_.push_back(last_[i].name);
    }
}

PowerTrace::~PowerTrace() {
    settled_.close();
    std::error_code ec;
    std::filesystem::remove(scratch_, ec);  // gone already after finish()
}

void PowerTrace::capture(double start_s, double end_s) {
    late_ = late_ || (settled_windows_ && std::size_t(start_s / window_s_) < settled_windows_);
    std::vector<BlockActivity> now = capture_activity(soc_);
    const std::vector<BlockActivity> d = activity_diff(now, last_);
    Segment s{start_s, std::max(end_s, start_s), {}};
    for (std::size_t i = 0; i < d.size(); ++i)
        if (i != ddr_index_) s.pj.push_back(power_.event_pj(d[i]));
    s.pj.push_back(power_.event_pj(d[ddr_index_]));
    segments_.push_back(std::move(s));
    last_ = std::move(now);
    last_end_s_ = std::max(last_end_s_, end_s);
}

void PowerTrace::capture_until(double now_s) { capture(std::min(last_end_s_, now_s), now_s); }

PowerTrace::Partial PowerTrace::sum(const std::vector<RecordedFrame>& frames, std::size_t first, std::size_t end,
                                    std::size_t n) const {
    const std::size_t cols = blocks_.size() + 1;  // + ddr
    const std::size_t stride = cols + 2;          // + static, arm (joules)
    Partial p{first, end - first, std::vector<double>((end - first) * stride, 0.0),
              std::vector<std::vector<double>>(end - first)};
    // Adds `j` joules spread evenly over [a, b] to column c (add(k, j) of window k), as a sum of
    // the whole run would (the zero-length case goes to the last window once n is known).
    auto spread = [&](double a, double b, double j, const auto& add) {
        if (j == 0) return;
        if (b <= a) {
            std::size_t k = std::size_t(a / window_s_);
            if (n) k = std::min(n - 1, k);
            if (k >= first && k < end) add(k - first, j);
            return;
        }
        for (std::size_t k = std::max(first, std::size_t(a / window_s_)); k < end && k * window_s_ < b; ++k) {
            const double lo = std::max(a, k * window_s_), hi = std::min(b, (k + 1) * window_s_);
            if (hi > lo) add(k - first, j * (hi - lo) / (b - a));
        }
    };
    auto to = [&](std::size_t c) { return [&p, stride, c](std::size_t k, double j) { p.w[k * stride + c] += j; }; };
    for (const Segment& s : segments_)
        for (std::size_t c = 0; c < cols; ++c) spread(s.start_s, s.end_s, s.pj[c] * 1e-12, to(c));
    // Clock trees while a frame is in the accelerator (all the time: a run-long term, at the end).
    if (power_.clock_gated_when_idle())
        for (std::size_t c = 0; c < blocks_.size(); ++c) {
            const double w = power_.clocked_w(blocks_[c]);
            for (std::size_t f = frames_from_; f < frames.size(); ++f)
                spread(frames[f].start_s, frames[f].result.interrupt_s,
                       w * (frames[f].result.interrupt_s - frames[f].start_s), to(c));
        }
    for (std::size_t f = frames_from_; f < frames.size(); ++f)  // active on top of idle while it reads back and tracks
        spread(frames[f].result.interrupt_s, frames[f].tracked_s,
               (power_.cpu_active_w() - power_.cpu_idle_w()) * (frames[f].tracked_s - frames[f].result.interrupt_s),
               [&p](std::size_t k, double j) { p.active[k].push_back(j); });
    return p;
}

void PowerTrace::settle(const std::vector<RecordedFrame>& frames, double t_s) {
    for (; frames_seen_ < frames.size(); ++frames_seen_)
        late_ = late_ || (settled_windows_ && std::size_t(frames[frames_seen_].start_s / window_s_) < settled_windows_);
    // One window short of t_s: the run's last window (where a capture of no length at its very
    // end goes) is never settled.
    const std::size_t end = std::size_t(t_s / window_s_);
    if (end < settled_windows_ + 2) return;
    const Partial p = sum(frames, settled_windows_, end - 1, 0);
    const std::size_t stride = blocks_.size() + 3;
    for (std::size_t k = 0; k < p.count; ++k) {
        settled_.write(reinterpret_cast<const char*>(&p.w[k * stride]), std::streamsize(stride * sizeof(double)));
        const std::uint64_t actives = p.active[k].size();
        settled_.write(reinterpret_cast<const char*>(&actives), sizeof actives);
        settled_.write(reinterpret_cast<const char*>(p.active[k].data()), std::streamsize(actives * sizeof(double)));
    }
    if (!settled_) throw std::runtime_error(scratch_ + ": cannot write");
    settled_windows_ = end - 1;
    // What reaches no window beyond the settled ones is done with.
    const double from_s = double(settled_windows_) * window_s_;
    auto reaches = [&](double a, double b) {
        return b <= a ? std::size_t(a / window_s_) >= settled_windows_ : from_s < b;
    };
    segments_.erase(std::remove_if(segments_.begin(), segments_.end(),
                                   [&](const Segment& s) { return !reaches(s.start_s, s.end_s); }),
                    segments_.end());
    while (frames_from_ < frames.size() &&
           !reaches(frames[frames_from_].start_s, frames[frames_from_].result.interrupt_s) &&
           !reaches(frames[frames_from_].result.interrupt_s, frames[frames_from_].tracked_s))
        ++frames_from_;
}

namespace {

// %g with 6 significant digits, as std::to_chars writes it (several times faster than snprintf,
// which dominated power.csv of a long run).
void append_g6(std::string& out, double v) {
    char cell[32];
    out.append(cell, std::to_chars(cell, cell + sizeof cell, v, std::chars_format::general, 6).ptr);
}

}  // namespace

PowerTrace::Written PowerTrace::finish(const std::vector<RecordedFrame>& frames, double end_s,
                                       const std::string& csv_path, const std::string& plot_path,
                                       const std::function<void(double, double, bool)>& total) {
    const std::size_t n = std::max<std::size_t>(1, std::size_t(std::ceil(end_s / window_s_)));
    const std::size_t cols = blocks_.size() + 1, stride = cols + 2;
    const Partial rest = sum(frames, settled_windows_, n, n);
    settled_.close();
    if (!settled_) throw std::runtime_error(scratch_ + ": cannot write");
    std::ifstream settled(scratch_, std::ios::binary);
    const bool write_csv = !csv_path.empty(), write_plot = !plot_path.empty();
    std::ofstream csv;
    if (write_csv) csv.open(csv_path, std::ios::binary);
    // The plot takes groups of `group` windows, each drawn at its first window's start with every
    // area's top the largest of the group: what a pixel column of the 1100-pixel-wide picture
    // showed when every window was drawn (the filled area reached the column's largest point),
    // while gnuplot, which holds every point of every area, stays bounded on a long run.
    const std::size_t group = (n + kPlotPoints - 1) / kPlotPoints, points = (n + group - 1) / group;
    // One stream per stacked area, each writing its own block of the file.
    std::vector<std::ofstream> areas(write_plot ? stride : 0);
    const std::vector<std::size_t> order = stack_order();
    if (write_plot) areas[0].open(plot_path, std::ios::binary | std::ios::trunc);
    for (std::size_t a = 1; a < areas.size(); ++a) {
        areas[a].open(plot_path, std::ios::binary | std::ios::in | std::ios::out);
        areas[a].seekp(std::streamoff(a * points * 2 * sizeof(double)));
    }
    std::vector<double> tops(stride);
    double group_ms = 0;
    std::string text = "time_ms";
    for (const auto& b : blocks_) text += "," + b + "_w";
    text += ",ddr_w,static_w,arm_w,total_w\n";
    // The run-long terms: clock trees when not gated, the DDR's background, static power and
    // the ARM's idle power, spread over [0, end_s] as a whole-run sum spreads them.
    std::vector<double> run_long(stride, 0.0);
    if (!power_.clock_gated_when_idle())
        for (std::size_t c = 0; c < blocks_.size(); ++c) run_long[c] = power_.clocked_w(blocks_[c]) * end_s;
    run_long[cols - 1] = power_.ddr_background_w() * end_s;
    run_long[cols] = power_.static_w() * end_s;
    run_long[cols + 1] = power_.cpu_idle_w() * end_s;
    std::vector<double> row(stride), actives;
    Written out{n, points, 0};
    char cell[32];
    for (std::size_t k = 0; k < n; ++k) {
        if (k < settled_windows_) {
            std::uint64_t count = 0;
            settled.read(reinterpret_cast<char*>(row.data()), std::streamsize(stride * sizeof(double)));
            settled.read(reinterpret_cast<char*>(&count), sizeof count);
            actives.resize(count);
            settled.read(reinterpret_cast<char*>(actives.data()), std::streamsize(count * sizeof(double)));
            if (!settled) throw std::runtime_error(scratch_ + ": cannot read back");
        } else {
            std::copy_n(rest.w.begin() + std::ptrdiff_t((k - rest.first) * stride), stride, row.begin());
            actives = rest.active[k - rest.first];
        }
        if (k * window_s_ < end_s) {
            const double lo = std::max(0.0, k * window_s_), hi = std::min(end_s, (k + 1) * window_s_);
            if (hi > lo)
                for (std::size_t c = 0; c < stride; ++c)
                    if (run_long[c] != 0) row[c] += run_long[c] * (hi - lo) / (end_s - 0.0);
        }
        for (double a : actives) row[cols + 1] += a;
        double sum = 0;
        for (double& v : row) {
            v /= window_s_;  // joules -> watts
            sum += v;
        }
        const double start_ms = double(k) * window_s_ * 1e3;
        if (write_csv) {
            text.append(cell, std::to_chars(cell, cell + sizeof cell, start_ms, std::chars_format::fixed, 6).ptr);
            for (double v : row) {
                text += ',';
                append_g6(text, v);
            }
            text += ',';
            append_g6(text, sum);
            text += '\n';
            if (text.size() > (1u << 16)) {  // written in pieces: the whole text of a long run is tens of MB
                csv << text;
                text.clear();
            }
        }
        if (k % group == 0) group_ms = start_ms;
        double top = 0;
        for (std::size_t a = 0; a < areas.size(); ++a) {
            top += row[order[a]];
            tops[a] = k % group == 0 ? top : std::max(tops[a], top);
            if ((k + 1) % group && k + 1 != n) continue;
            const double record[2] = {group_ms, tops[a]};
            areas[a].write(reinterpret_cast<const char*>(record), sizeof record);
        }
        total(start_ms, sum, k == 0 || k + 1 == n);
        out.peak_w = std::max(out.peak_w, sum);
    }
    if (write_csv) {
        csv << text;
        csv.close();
        if (!csv) throw std::runtime_error(csv_path + ": cannot write");
    }
    for (std::ofstream& a : areas) {
        a.close();
        if (!a) throw std::runtime_error(plot_path + ": cannot write");
    }
    settled.close();
    std::filesystem::remove(scratch_);
    return out;
}

std::vector<std::size_t> PowerTrace::stack_order() const {
    const std::size_t cols = blocks_.size() + 1;  // the blocks, then ddr, static, arm
    std::vector<std::size_t> order{cols, cols - 1, cols + 1};
    for (std::size_t b = 0; b + 1 < cols; ++b) order.push_back(b);
    return order;
}

std::string PowerTrace::gnuplot_script(std::size_t n, const std::string& data_name, const std::string& png_name) const {
    // Stacked areas: area a (0 .. areas-1) is the sum of the first a+1 columns of stack_order(),
    // drawn largest first, each from its own block of the plot data finish() wrote (gnuplot reads
    // only that block).
    const std::vector<std::size_t> order = stack_order();
    auto area = [&](std::size_t a) {
        return "'" + gnuplot_text(data_name) + "' binary record=" + std::to_string(n) +
               " skip=" + std::to_string(a * n * 2 * sizeof(double)) + " format='%2double' using 1:2";
    };
    std::string gp = "set terminal pngcairo size 1100,560\nset output '" + gnuplot_text(png_name) +
                     "'\nset termoption noenhanced\nset title 'Power over time (stacked; static, DDR and ARM at the "
                     "base)'\nset xlabel 'simulated time (ms)'\nset ylabel 'power (W)'\nset grid\n"
                     "set key outside right top\nset style fill solid 0.85 noborder\nplot ";
    std::vector<std::string> names = blocks_;
    for (const char* extra : {"ddr", "static", "arm"}) names.push_back(extra);
    // The base in greys; the blocks in 20 distinct colours (gnuplot's default cycle repeats after 8).
    static const char* kBase[] = {"#d9d9d9", "#b0b0b0", "#8a8a8a"};
    static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                                     "#bcbd22", "#17becf", "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5",
                                     "#c49c94", "#f7b6d2", "#dbdb8d", "#9edae5", "#393b79", "#637939"};
    for (std::size_t a = order.size(); a-- > 0;)
        gp += area(a) + " with filledcurves x1 lc rgb '" + (a < 3 ? kBase[a] : kColours[(a - 3) % 20]) + "' title '" +
              gnuplot_text(names[order[a]]) + "'" + (a > 0 ? ", " : "\n");
    return gp;
}

}  // namespace orbvp
