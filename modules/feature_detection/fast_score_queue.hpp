// The FAST stage's scorer behind a small queue (fast.score_per_cycle, fast.score_queue_depth):
// the segment test passes every pixel at the stream's rate, the candidates (pixels that pass it)
// wait in a queue for a scorer that takes `score_per_cycle` of them a cycle. A row whose
// candidates cluster fills the queue; the segment test, and with it the stream, then waits for a
// free entry, and the row ends when the scorer has scored its last candidate. The scores, and so
// the features, are the same in any order; only the row's cycles depend on the image.
#pragma once
#include <cstdint>
#include <vector>

namespace orbvp {

class FastScoreQueue {
public:
    // score_per_cycle > 0; depth: candidates waiting besides the one being scored.
    FastScoreQueue(double score_per_cycle, int depth);

    // Cycles the row of `width` pixels at `pixels_per_clock` takes beyond its pixels
    // (ceil(width / pixels_per_clock)), given the row's scores (a candidate where > 0).
    std::uint64_t row_stall_cycles(const int* scores, int width, double pixels_per_clock);
    // Candidates the last row put into the queue.
    std::uint64_t last_candidates() const { return candidates_; }

private:
    double service_;  // cycles the scorer spends on one candidate
    int depth_;
    std::vector<double> done_;  // when each of the last depth + 1 candidates left the scorer (a ring)
    std::uint64_t candidates_ = 0;
};

}  // namespace orbvp
