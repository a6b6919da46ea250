// Feature selection as the hardware does it, in two passes over a level's corners (raster
// order): top_n histograms the scores, finds the score s at which the count from the top
// reaches N, keeps every corner above s and the first corners at s; grid keeps, per cell, a
// list of its strongest corners, a newcomer replacing the weakest (the latest of equal scores)
// only when stronger. Both keep exactly the N strongest, ties to the earlier corner.
#pragma once
#include <vector>

#include "modules/feature_detection/feature_selection_params.hpp"

namespace orbvp {

// Scores are 8-bit: FAST's score of an 8-bit image is below 256.
constexpr int kScoreBins = 256;

struct SelectionCandidate {
    int x, y, score;
};

class FeatureSelector {
public:
    // level_width: the level's width, for the grid's cells per row.
    FeatureSelector(const SelectionConfig& cfg, int level_width);

    // Pass 1: one candidate, in raster order.
    void observe(const SelectionCandidate& c);
    // Between the passes; returns the steps it took (top_n: the histogram's bins; grid: the
    // cells' list entries).
    int resolve();
    // Pass 2: whether candidate `index` (its order in pass 1) is kept.
    bool kept(int index, const SelectionCandidate& c);

    int observed() const { return observed_; }

private:
    int cell_of(const SelectionCandidate& c) const;

    SelectionConfig cfg_;
    int cells_per_row_ = 0, observed_ = 0;
    std::vector<int> histogram_;
    int threshold_ = 0, at_threshold_ = 0;  // top_n: keep > threshold_, and at_threshold_ of those equal to it
    struct Slot {
        int index, score;
    };
    std::vector<std::vector<Slot>> cells_;  // grid: each cell's strongest so far
    std::vector<char> keep_;                // grid: by index, after resolve()
};

// The indices (ascending) of `candidates` the configured selection keeps.
std::vector<int> select_features(const std::vector<SelectionCandidate>& candidates, const SelectionConfig& cfg,
                                 int level_width);

}  // namespace orbvp
