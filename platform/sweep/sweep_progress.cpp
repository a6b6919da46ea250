#include "platform/sweep/sweep_progress.hpp"

#include <cstdio>
#include <unistd.h>

#include "platform/host/verbosity.hpp"

namespace orbvp {

SweepProgress::SweepProgress(std::size_t total) : total_(total), tty_(::isatty(STDERR_FILENO) == 1) {}

SweepProgress::~SweepProgress() {
    if (tty_ && finished_ > 0 && !Verbosity::quiet()) std::fputc('\n', stderr);
}

void SweepProgress::done(const std::string& what, bool ok, bool reused) {
    std::lock_guard<std::mutex> lock(m_);
    ++finished_;
    failed_ += ok ? 0 : 1;
    ran_ += reused ? 0 : 1;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    // The ETA counts only the points that ran: reused ones cost nothing.
    const std::size_t left = total_ - finished_;
    const double eta = ran_ > 0 ? elapsed / double(ran_) * double(left) : 0.0;
    if (Verbosity::quiet()) return;  // -q: errors only (a failed point is in results.csv and the exit code)
    if (tty_) {
        const int width = 30, filled = int(double(width) * double(finished_) / double(total_));
        std::fprintf(stderr, "\r[%.*s%.*s] %zu/%zu %3.0f%%  %zu failed  ETA %d:%02d ", filled,
                     "##############################", width - filled, "..............................", finished_,
                     total_, 100.0 * double(finished_) / double(total_), failed_, int(eta) / 60, int(eta) % 60);
    } else {
        std::fprintf(stderr, "sweep: %zu/%zu %s %s%s\n", finished_, total_, what.c_str(), ok ? "ok" : "FAILED",
                     reused ? " (done before, reused)" : "");
    }
    std::fflush(stderr);
}

}  // namespace orbvp
