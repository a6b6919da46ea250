// A progress bar with the time left, redrawn in place on stderr, only when stderr is a terminal
// and -q was not given: logs, CI and Slurm output files never see it, and no output file
// changes. Used by `orbvp sweep` (a point at a time) and `orbvp run` (a frame at a time).
#pragma once
#include <chrono>
#include <cstddef>
#include <string>

namespace orbvp {

class ProgressBar {
public:
    // `delay_s`: nothing is drawn before that much time has passed (a short run stays silent).
    explicit ProgressBar(std::size_t total, double delay_s = 0);
    ~ProgressBar() { finish(); }
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // "[####......] done/total  pct%<extra>  ETA m:ss", the time left from `eta_s`, or from the
    // time so far when eta_s < 0. Redrawn at most ten times a second, and at the end.
    void draw(std::size_t done, const std::string& extra = "", double eta_s = -1);
    void finish();  // ends the line, if one was drawn
    double elapsed_s() const;
    static bool terminal();  // stderr is a terminal and not -q

private:
    std::size_t total_;
    double delay_s_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now(), last_{};
};

}  // namespace orbvp
