// Power over time (power.csv, power.png): the activity of every block captured after each
// Control Unit command and at each frame's end, its energy spread evenly over the span it
// happened in, then summed into windows of power.window_us with each block's clock tree, the
// device's static power, the DDR (its events and background) and the ARM (active while it
// reads back and tracks a frame, idle otherwise).
//
// A long run has hundreds of thousands of windows. Those nothing recorded later can reach are
// summed while the run goes on (settle) and set aside in a temporary file; the background
// terms, spread over the whole run, are added at the end (its length is known only then), in
// the order a whole-run sum adds them, so every window is the same double.
#pragma once
#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "platform/power/power_model.hpp"
#include "platform/trace/recorded_frame.hpp"

namespace orbvp {

class PowerTrace {
public:
    // `scratch`: the temporary file of the settled windows (removed by finish and on destruction).
    PowerTrace(const Soc& soc, const PowerModel& power, double window_s, std::string scratch);
    ~PowerTrace();
    PowerTrace(const PowerTrace&) = delete;
    PowerTrace& operator=(const PowerTrace&) = delete;

    // The activity since the last capture happened during [start_s, end_s].
    void capture(double start_s, double end_s);
    // ... during [the end of the last capture, now_s].
    void capture_until(double now_s);

    // Sums the windows before `t_s` (all `frames` reported so far, and nothing captured or
    // reported later starts before t_s) and sets them aside.
    void settle(const std::vector<RecordedFrame>& frames, double t_s);
    // A capture or frame reached a window set aside already: the windows would differ from the
    // run's.
    bool late() const { return late_; }

    // power.png draws at most this many points per stacked area (groups of windows beyond it).
    static constexpr std::size_t kPlotPoints = 4096;
    struct Written {
        std::size_t windows = 0;
        std::size_t plot_points = 0;  // records per area in the plot data
        double peak_w = 0;            // the largest total
    };
    // At the end (end_s: the run's length): every window in order into power.csv at csv_path
    // (header "time_ms,<block>_w...,ddr_w,static_w,arm_w,total_w", one row per window: its
    // start) and the plot data at plot_path: native doubles, per stacked area (whose top is the
    // running sum of the columns in stack_order()) a block of at most kPlotPoints (start in ms, top) records, so
    // gnuplot reads only its own block (parsing power.csv's text once per area cost more than the
    // whole simulation). An empty path: that file is not written (its figures still come back).
    // Throws std::runtime_error naming a file that cannot be written. `total`
    // gets each window's start (ms), total (W) and whether it is the first or the last window.
    Written finish(const std::vector<RecordedFrame>& frames, double end_s, const std::string& csv_path,
                   const std::string& plot_path, const std::function<void(double, double, bool)>& total);
    // A stacked plot of `points` records per area of the plot data `data_name` into `png_name`
    // (fixed names in gnuplot's folder, GnuplotSession::file): the gnuplot script.
    std::string gnuplot_script(std::size_t points, const std::string& data_name, const std::string& png_name) const;

private:
    struct Segment {
        double start_s, end_s;
        std::vector<double> pj;  // per block column, then the DDR
    };
    // The sums of windows [first, first + count) of the segments and frames still held: every
    // column but the run-long terms, and the ARM's active terms apart (they come after its idle
    // term); n: the run's window count once known (0 during the run).
    struct Partial {
        std::size_t first = 0, count = 0;
        std::vector<double> w;                    // per window: the blocks, ddr, static, arm (joules)
        std::vector<std::vector<double>> active;  // per window: the ARM's active terms in frame order
    };
    Partial sum(const std::vector<RecordedFrame>& frames, std::size_t first, std::size_t end, std::size_t n) const;
    // The plot's stack, bottom up, as power.csv's columns: the run-long base (static, DDR, ARM)
    // first, so that the blocks' small varying shares sit on it instead of being split by it.
    std::vector<std::size_t> stack_order() const;

    const Soc& soc_;
    const PowerModel& power_;
    double window_s_;
    std::string scratch_;
    std::ofstream settled_;  // the windows [0, settled_windows_): Partial rows, active count, active terms
    std::size_t settled_windows_ = 0;
    std::size_t frames_from_ = 0;      // frames before it reach no window beyond the settled ones
    std::size_t frames_seen_ = 0;      // frames reported at the last settle
    std::vector<std::string> blocks_;  // every block but the DDR, which has its own column
    std::size_t ddr_index_ = 0;
    std::vector<BlockActivity> last_;
    double last_end_s_ = 0;
    std::vector<Segment> segments_;  // those reaching a window not settled
    bool late_ = false;
};

}  // namespace orbvp
