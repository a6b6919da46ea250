// Power over time (power.csv, power.png): the activity of every block captured after each
// Control Unit command and at each frame's end, its energy spread evenly over the span it
// happened in, then summed into windows of power.window_us with each block's clock tree, the
// device's static power, the DDR (its events and background) and the ARM (active while it
// reads back and tracks a frame, idle otherwise).
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "platform/power_model.hpp"
#include "platform/recorded_frame.hpp"

namespace orbvp {

class PowerTrace {
public:
    PowerTrace(const Soc& soc, const PowerModel& power);

    // The activity since the last capture happened during [start_s, end_s].
    void capture(double start_s, double end_s);
    // ... during [the end of the last capture, now_s].
    void capture_until(double now_s);

    // The power of each column in each window of window_s up to end_s (W): computed once,
    // then printed, plotted and summed by the functions below. One array, window after window:
    // a long run has hundreds of thousands of windows (a vector per window cost a third more).
    struct Windows {
        double window_s = 0;
        std::size_t columns = 0;  // the blocks, ddr, static, arm
        std::vector<double> w;    // w[k * columns + c]
        std::size_t count() const { return columns ? w.size() / columns : 0; }
        const double* row(std::size_t k) const { return w.data() + k * columns; }
        double start_ms(std::size_t k) const { return double(k) * window_s * 1e3; }
        double total(std::size_t k) const;  // the row's sum, in column order
    };
    Windows windows(const std::vector<RecordedFrame>& frames, double window_s, double end_s) const;

    // Header "time_ms,<block>_w...,static_w,ddr_w,arm_w,total_w", one row per window (its start),
    // written to `out` (a long run's text is tens of MB).
    void csv(std::ostream& out, const Windows& w) const;
    double peak_w(const Windows& w) const;
    // The windows as gnuplot reads them fastest: native doubles, per stacked area (each area's
    // top is the running sum of the columns) a block of (window start in ms, top) records, so
    // each area reads only its own block. Parsing power.csv's text once per area cost more than
    // the whole simulation; reading every column per area still cost a third of gnuplot's time.
    void write_plot_data(const Windows& w, const std::string& path) const;
    // A stacked plot of the plot data of w (written at data_path) into png_path: the gnuplot script.
    std::string gnuplot_script(const Windows& w, const std::string& data_path, const std::string& png_path) const;

private:
    struct Segment {
        double start_s, end_s;
        std::vector<double> pj;  // per block column
    };

    const Soc& soc_;
    const PowerModel& power_;
    std::vector<std::string> blocks_;  // every block but the DDR, which has its own column
    std::size_t ddr_index_ = 0;
    std::vector<BlockActivity> last_;
    double last_end_s_ = 0;
    std::vector<Segment> segments_;
};

}  // namespace orbvp
