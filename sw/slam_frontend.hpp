// The SLAM front end the ARM task hands features to: frame-to-frame tracking, the first thing
// a visual SLAM pipeline does with ORB features. Each feature is matched, by Hamming distance
// of the descriptors, against the previous frame's features of the same pyramid level within
// a search window (level-0
// pixels), cross-checked both ways.
#pragma once
#include <cstdint>
#include <vector>

#include "modules/common/feature.hpp"

namespace orbvp::sw {

struct TrackingResult {
    int features = 0;
    int matches = 0;  // cross-checked nearest neighbours within the window and max_distance
    double mean_distance = 0;
    std::uint64_t distances = 0;  // descriptor distances computed: the work, for the CPU time model
};

class SlamFrontend {
public:
    // level_scale: scale^k of each level, to put all features in level-0 pixels.
    SlamFrontend(std::vector<double> level_scale, double search_radius = 64, int max_distance = 64)
        : scale_(std::move(level_scale)), radius_(search_radius), max_distance_(max_distance) {}
    TrackingResult track(const std::vector<Feature>& features);

private:
    struct Point {
        double x, y;
        int level;
        std::uint64_t d[4];  // the descriptor as four words, for a fast Hamming distance
    };
    std::vector<Point> to_points(const std::vector<Feature>& f) const;
    void keep_as_previous(std::vector<Point> pts);

    std::vector<double> scale_;
    double radius_;
    int max_distance_;
    std::vector<Point> previous_;  // the last frame's features, in grid-cell order
    std::vector<int> cell_start_;  // first index of each cell in previous_ (+ one past the end)
    int grid_w_ = 0, grid_h_ = 0;
};

}  // namespace orbvp::sw
