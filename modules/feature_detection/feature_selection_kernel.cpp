#include "modules/feature_detection/feature_selection_kernel.hpp"

#include <algorithm>

namespace orbvp {

FeatureSelector::FeatureSelector(const SelectionConfig& cfg, int level_width) : cfg_(cfg) {
    if (cfg_.selection == FeatureSelection::TopN) histogram_.assign(kScoreBins, 0);
    if (cfg_.selection == FeatureSelection::Grid)
        cells_per_row_ = (level_width + cfg_.grid_cell_px - 1) / cfg_.grid_cell_px;
}

int FeatureSelector::cell_of(const SelectionCandidate& c) const {
    return (c.y / cfg_.grid_cell_px) * cells_per_row_ + c.x / cfg_.grid_cell_px;
}

void FeatureSelector::observe(const SelectionCandidate& c) {
    const int index = observed_++;
    if (cfg_.selection == FeatureSelection::TopN) {
        ++histogram_[std::size_t(std::clamp(c.score, 0, kScoreBins - 1))];
    } else if (cfg_.selection == FeatureSelection::Grid) {
        const std::size_t cell = std::size_t(cell_of(c));
        if (cell >= cells_.size()) cells_.resize(cell + 1);
        std::vector<Slot>& list = cells_[cell];
        if (int(list.size()) < cfg_.grid_per_cell) {
            list.push_back({index, c.score});
            return;
        }
        // The weakest: lowest score, of equal scores the latest (it loses the tie).
        auto weakest = std::min_element(list.begin(), list.end(), [](const Slot& a, const Slot& b) {
            return a.score != b.score ? a.score < b.score : a.index > b.index;
        });
        if (c.score > weakest->score) *weakest = {index, c.score};
    }
}

int FeatureSelector::resolve() {
    if (cfg_.selection == FeatureSelection::TopN) {
        // From the top bin down until the count reaches N: keep what lies above, and as many
        // of the threshold bin (the earliest) as N still takes.
        int above = 0;
        threshold_ = -1;
        at_threshold_ = 0;
        for (int s = kScoreBins - 1; s >= 0; --s) {
            const int n = histogram_[std::size_t(s)];
            if (above + n >= cfg_.top_n) {
                threshold_ = s;
                at_threshold_ = cfg_.top_n - above;
                break;
            }
            above += n;
        }
        return kScoreBins;
    }
    if (cfg_.selection == FeatureSelection::Grid) {
        keep_.assign(std::size_t(observed_), 0);
        int steps = 0;
        for (const auto& list : cells_)
            for (const Slot& s : list) {
                keep_[std::size_t(s.index)] = 1;
                ++steps;
            }
        return steps;
    }
    return 0;
}

bool FeatureSelector::kept(int index, const SelectionCandidate& c) {
    if (cfg_.selection == FeatureSelection::TopN) {
        const int s = std::clamp(c.score, 0, kScoreBins - 1);
        if (s > threshold_) return true;
        if (s == threshold_ && at_threshold_ > 0) return --at_threshold_, true;
        return false;
    }
    if (cfg_.selection == FeatureSelection::Grid) return keep_[std::size_t(index)] != 0;
    return true;
}

std::vector<int> select_features(const std::vector<SelectionCandidate>& candidates, const SelectionConfig& cfg,
                                 int level_width) {
    FeatureSelector sel(cfg, level_width);
    for (const auto& c : candidates) sel.observe(c);
    sel.resolve();
    std::vector<int> out;
    for (int i = 0; i < int(candidates.size()); ++i)
        if (sel.kept(i, candidates[std::size_t(i)])) out.push_back(i);
    return out;
}

}  // namespace orbvp
