#include "platform/sweep/sweep_progress.hpp"

#include <cstdio>

#include "platform/host/verbosity.hpp"

namespace orbvp {

void SweepProgress::done(const std::string& what, bool ok, bool reused) {
    std::lock_guard<std::mutex> lock(m_);
    ++finished_;
    failed_ += ok ? 0 : 1;
    ran_ += reused ? 0 : 1;
    if (Verbosity::quiet()) return;  // -q: errors only (a failed point is in results.csv and the exit code)
    if (ProgressBar::terminal()) {
        // The ETA counts only the points that ran: reused ones cost nothing.
        const double eta = ran_ > 0 ? bar_.elapsed_s() / double(ran_) * double(total_ - finished_) : 0.0;
        bar_.draw(finished_, "  " + std::to_string(failed_) + " failed", eta);
    } else {
        std::fprintf(stderr, "sweep: %zu/%zu %s %s%s\n", finished_, total_, what.c_str(), ok ? "ok" : "FAILED",
                     reused ? " (done before, reused)" : "");
        std::fflush(stderr);
    }
}

}  // namespace orbvp
