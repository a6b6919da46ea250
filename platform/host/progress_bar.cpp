#include "platform/host/progress_bar.hpp"

#include <cstdio>
#include <unistd.h>

#include "platform/host/verbosity.hpp"

namespace orbvp {

ProgressBar::ProgressBar(std::size_t total, double delay_s) : total_(total), delay_s_(delay_s) {}

bool ProgressBar::terminal() { return ::isatty(STDERR_FILENO) == 1 && !Verbosity::quiet(); }

double ProgressBar::elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void ProgressBar::draw(std::size_t done, const std::string& extra, double eta_s) {
    if (total_ == 0 || !terminal()) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = elapsed_s();
    if (elapsed < delay_s_ || (done < total_ && shown_ && now - last_ < std::chrono::milliseconds(100))) return;
    last_ = now;
    shown_ = true;
    if (eta_s < 0) eta_s = done > 0 ? elapsed / double(done) * double(total_ - done) : 0.0;
    const int width = 30, filled = int(double(width) * double(done) / double(total_));
    std::fprintf(stderr, "\r[%.*s%.*s] %zu/%zu %3.0f%%%s  ETA %d:%02d ", filled, "##############################",
                 width - filled, "..............................", done, total_, 100.0 * double(done) / double(total_),
                 extra.c_str(), int(eta_s) / 60, int(eta_s) % 60);
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (!shown_) return;
    std::fputc('\n', stderr);
    shown_ = false;
}

}  // namespace orbvp
