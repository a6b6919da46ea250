#include "platform/power_trace.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace orbvp {

PowerTrace::PowerTrace(const Soc& soc, const PowerModel& power) : soc_(soc), power_(power), last_(capture_activity(soc)) {
    for (std::size_t i = 0; i < last_.size(); ++i) {
        if (last_[i].name == "ddr") ddr_index_ = i;
        else blocks_.push_back(last_[i].name);
    }
}

void PowerTrace::capture(double start_s, double end_s) {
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

PowerTrace::Windows PowerTrace::windows(const std::vector<RecordedFrame>& frames, double window_s, double end_s) const {
    const std::size_t n = std::max<std::size_t>(1, std::size_t(std::ceil(end_s / window_s)));
    const std::size_t cols = blocks_.size() + 1;  // + ddr
    const std::size_t stride = cols + 2;            // + static, arm (joules)
    std::vector<double> w(n * stride, 0.0);
    // Adds `j` joules spread evenly over [a, b] to column c.
    auto spread = [&](std::size_t c, double a, double b, double j) {
        if (j == 0) return;
        if (b <= a) {
            w[std::min(n - 1, std::size_t(a / window_s)) * stride + c] += j;
            return;
        }
        for (std::size_t k = std::size_t(a / window_s); k < n && k * window_s < b; ++k) {
            const double lo = std::max(a, k * window_s), hi = std::min(b, (k + 1) * window_s);
            if (hi > lo) w[k * stride + c] += j * (hi - lo) / (b - a);
        }
    };
    for (const Segment& s : segments_)
        for (std::size_t c = 0; c < cols; ++c) spread(c, s.start_s, s.end_s, s.pj[c] * 1e-12);
    // Clock trees: all the time, or while a frame is in the accelerator.
    for (std::size_t c = 0; c < blocks_.size(); ++c) {
        const double p = power_.clocked_w(blocks_[c]);
        if (!power_.clock_gated_when_idle()) spread(c, 0, end_s, p * end_s);
        else
            for (const auto& f : frames) spread(c, f.start_s, f.result.interrupt_s, p * (f.result.interrupt_s - f.start_s));
    }
    spread(cols - 1, 0, end_s, power_.ddr_background_w() * end_s);
    spread(cols, 0, end_s, power_.static_w() * end_s);
    spread(cols + 1, 0, end_s, power_.cpu_idle_w() * end_s);
    for (const auto& f : frames)  // active on top of idle while it reads back and tracks
        spread(cols + 1, f.result.interrupt_s, f.tracked_s,
               (power_.cpu_active_w() - power_.cpu_idle_w()) * (f.tracked_s - f.result.interrupt_s));
    for (double& v : w) v /= window_s;  // joules -> watts
    return {window_s, stride, std::move(w)};
}

namespace {

// %g with 6 significant digits, as std::to_chars writes it (several times faster than snprintf,
// which dominated power.csv of a long run).
void append_g6(std::string& out, double v) {
    char cell[32];
    out.append(cell, std::to_chars(cell, cell + sizeof cell, v, std::chars_format::general, 6).ptr);
}

}  // namespace

double PowerTrace::Windows::total(std::size_t k) const {
    double t = 0;
    for (std::size_t c = 0; c < columns; ++c) t += row(k)[c];
    return t;
}

void PowerTrace::csv(std::ostream& out, const Windows& w) const {
    std::string text = "time_ms";
    for (const auto& b : blocks_) text += "," + b + "_w";
    text += ",ddr_w,static_w,arm_w,total_w\n";
    char cell[32];
    for (std::size_t k = 0; k < w.count(); ++k) {
        text.append(cell, std::to_chars(cell, cell + sizeof cell, w.start_ms(k), std::chars_format::fixed, 6).ptr);
        for (std::size_t c = 0; c < w.columns; ++c) {
            text += ',';
            append_g6(text, w.row(k)[c]);
        }
        text += ',';
        append_g6(text, w.total(k));
        text += '\n';
        if (text.size() > (1u << 16)) {  // written in pieces: the whole text of a long run is tens of MB
            out << text;
            text.clear();
        }
    }
    out << text;
}

double PowerTrace::peak_w(const Windows& w) const {
    double peak = 0;
    for (std::size_t k = 0; k < w.count(); ++k) peak = std::max(peak, w.total(k));
    return peak;
}

void PowerTrace::write_plot_data(const Windows& w, const std::string& path) const {
    const std::size_t areas = blocks_.size() + 3, n = w.count();  // blocks, ddr, static, arm
    std::ofstream out(path, std::ios::binary);
    std::vector<double> block(2 * n);  // one area at a time: a long run's windows are not copied whole
    for (std::size_t a = 0; a < areas; ++a) {
        for (std::size_t k = 0; k < n; ++k) {
            double top = 0;
            for (std::size_t c = 0; c <= a; ++c) top += w.row(k)[c];
            block[2 * k] = w.start_ms(k);
            block[2 * k + 1] = top;
        }
        out.write(reinterpret_cast<const char*>(block.data()), std::streamsize(block.size() * sizeof(double)));
    }
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
}

std::string PowerTrace::gnuplot_script(const Windows& w, const std::string& data_path, const std::string& png_path) const {
    // Stacked areas: area a (0 .. areas-1) is the sum of the first a+1 columns, drawn largest
    // first, each from its own block of write_plot_data's file (gnuplot reads only that block).
    const std::size_t areas = blocks_.size() + 3, n = w.count();
    auto area = [&](std::size_t a) {
        return "'" + data_path + "' binary record=" + std::to_string(n) + " skip=" + std::to_string(a * n * 2 * sizeof(double)) +
               " format='%2double' using 1:2";
    };
    std::string gp = "set terminal pngcairo size 1100,560\nset output '" + png_path +
                     "'\nset termoption noenhanced\nset title 'Power over time (stacked)'\n"
                     "set xlabel 'simulated time (ms)'\nset ylabel 'power (W)'\nset grid\nset key outside right top\n"
                     "set style fill solid 0.85 noborder\nplot ";
    std::vector<std::string> names = blocks_;
    for (const char* extra : {"ddr", "static", "arm"}) names.push_back(extra);
    // Distinct colours for up to 20 areas (gnuplot's default cycle repeats after 8).
    static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                                     "#7f7f7f", "#bcbd22", "#17becf", "#aec7e8", "#ffbb78", "#98df8a", "#ff9896",
                                     "#c5b0d5", "#c49c94", "#f7b6d2", "#dbdb8d", "#9edae5", "#393b79"};
    for (std::size_t a = areas; a-- > 0;)
        gp += area(a) + " with filledcurves x1 lc rgb '" + kColours[a % 20] + "' title '" + names[a] + "'" + (a > 0 ? ", " : "\n");
    return gp;
}

}  // namespace orbvp
