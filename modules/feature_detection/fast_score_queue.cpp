#include "modules/feature_detection/fast_score_queue.hpp"

#include <algorithm>
#include <cmath>

namespace orbvp {

FastScoreQueue::FastScoreQueue(double score_per_cycle, int depth)
    : service_(1.0 / score_per_cycle), depth_(depth), done_(std::size_t(depth) + 1, 0.0) {}

std::uint64_t FastScoreQueue::row_stall_cycles(const int* scores, int width, double pixels_per_clock) {
    // Event by event rather than clock by clock: a row has few candidates among its pixels.
    // Times are cycles from the row's first pixel; the stream's pixel x leaves the segment test
    // at x / pixels_per_clock plus what the stream has waited so far.
    const std::size_t slots = done_.size();
    double waited = 0, scorer_free = 0;
    candidates_ = 0;
    for (int x = 0; x < width; ++x) {
        if (scores[x] <= 0) continue;
        double arrive = double(x) / pixels_per_clock + waited;
        // The queue and the scorer hold depth + 1 candidates: this one needs the one that many
        // places ahead of it to have left the scorer.
        if (candidates_ >= slots) {
            const double free_at = done_[candidates_ % slots];
            if (free_at > arrive) waited += free_at - arrive, arrive = free_at;
        }
        scorer_free = std::max(arrive, scorer_free) + service_;
        done_[candidates_ % slots] = scorer_free;
        ++candidates_;
    }
    const double pixels = std::ceil(double(width) / pixels_per_clock);
    const double end = std::ceil(std::max(double(width) / pixels_per_clock + waited, scorer_free));
    return end > pixels ? std::uint64_t(end - pixels) : 0;
}

}  // namespace orbvp
