#include "sw/slam_frontend.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace orbvp::sw {

int hamming(const Descriptor& a, const Descriptor& b) {
    int d = 0;
    for (std::size_t i = 0; i < a.size(); i += 8) {
        std::uint64_t x, y;
        std::memcpy(&x, &a[i], 8);
        std::memcpy(&y, &b[i], 8);
        d += __builtin_popcountll(x ^ y);
    }
    return d;
}

std::vector<SlamFrontend::Point> SlamFrontend::to_points(const std::vector<Feature>& fs) const {
    std::vector<Point> p;
    p.reserve(fs.size());
    for (const auto& f : fs) {
        const double s = scale_.at(std::size_t(f.level));
        p.push_back({f.x * s, f.y * s, &f.descriptor});
    }
    std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) { return a.y < b.y; });
    return p;
}

TrackingResult SlamFrontend::track(const std::vector<Feature>& features) {
    TrackingResult r;
    r.features = int(features.size());
    const auto cur = to_points(features), prev = to_points(previous_);
    constexpr int kNone = std::numeric_limits<int>::max();
    std::vector<int> best_cur(cur.size(), kNone), best_prev(prev.size(), kNone);
    std::vector<int> arg_cur(cur.size(), -1), arg_prev(prev.size(), -1);
    std::size_t lo = 0;
    for (std::size_t i = 0; i < cur.size(); ++i) {
        while (lo < prev.size() && prev[lo].y < cur[i].y - radius_) ++lo;
        for (std::size_t j = lo; j < prev.size() && prev[j].y <= cur[i].y + radius_; ++j) {
            const double dx = prev[j].x - cur[i].x, dy = prev[j].y - cur[i].y;
            if (dx * dx + dy * dy > radius_ * radius_) continue;
            const int d = hamming(*cur[i].d, *prev[j].d);
            if (d < best_cur[i]) best_cur[i] = d, arg_cur[i] = int(j);
            if (d < best_prev[j]) best_prev[j] = d, arg_prev[j] = int(i);
        }
    }
    long long sum = 0;
    for (std::size_t i = 0; i < cur.size(); ++i) {
        const int j = arg_cur[i];
        if (j < 0 || best_cur[i] > max_distance_ || arg_prev[std::size_t(j)] != int(i)) continue;
        ++r.matches;
        sum += best_cur[i];
    }
    r.mean_distance = r.matches ? double(sum) / r.matches : 0;
    previous_ = features;
    return r;
}

}  // namespace orbvp::sw
