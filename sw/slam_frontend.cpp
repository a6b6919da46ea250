#include "sw/slam_frontend.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace orbvp::sw {

namespace {
// Bit count without a popcount instruction: the build targets baseline x86-64, where
// __builtin_popcountll is a library call.
inline int bit_count(std::uint64_t v) {
    v = v - ((v >> 1) & 0x5555555555555555ull);
    v = (v & 0x3333333333333333ull) + ((v >> 2) & 0x3333333333333333ull);
    v = (v + (v >> 4)) & 0x0F0F0F0F0F0F0F0Full;
    return int((v * 0x0101010101010101ull) >> 56);
}

inline int distance(const std::uint64_t* a, const std::uint64_t* b) {
    return bit_count(a[0] ^ b[0]) + bit_count(a[1] ^ b[1]) + bit_count(a[2] ^ b[2]) + bit_count(a[3] ^ b[3]);
}
}  // namespace

int hamming(const Descriptor& a, const Descriptor& b) {
    std::uint64_t x[4], y[4];
    std::memcpy(x, a.data(), 32);
    std::memcpy(y, b.data(), 32);
    return distance(x, y);
}

std::vector<SlamFrontend::Point> SlamFrontend::to_points(const std::vector<Feature>& fs) const {
    std::vector<Point> p(fs.size());
    for (std::size_t i = 0; i < fs.size(); ++i) {
        const double s = scale_.at(std::size_t(fs[i].level));
        p[i].x = fs[i].x * s;
        p[i].y = fs[i].y * s;
        p[i].level = fs[i].level;
        std::memcpy(p[i].d, fs[i].descriptor.data(), 32);
    }
    return p;
}

TrackingResult SlamFrontend::track(const std::vector<Feature>& features) {
    TrackingResult r;
    r.features = int(features.size());
    const auto cur = to_points(features), prev = to_points(previous_);
    constexpr int kNone = std::numeric_limits<int>::max();
    std::vector<int> best_cur(cur.size(), kNone), best_prev(prev.size(), kNone);
    std::vector<int> arg_cur(cur.size(), -1), arg_prev(prev.size(), -1);
    // The previous features sorted into a grid of radius-sized cells (counting sort): a
    // feature's window touches 3x3 cells. Cells hold indices in increasing order, and ties go to
    // the lowest index, so the result does not depend on the visiting order.
    double max_x = 0, max_y = 0;
    for (const auto& q : prev) max_x = std::max(max_x, q.x), max_y = std::max(max_y, q.y);
    const int gw = int(max_x / radius_) + 1, gh = int(max_y / radius_) + 1, levels = int(scale_.size());
    auto cell_of = [&](const Point& q) { return (q.level * gh + int(q.y / radius_)) * gw + int(q.x / radius_); };
    std::vector<int> start(std::size_t(gw) * gh * levels + 1, 0), order(prev.size());
    for (const auto& q : prev) ++start[std::size_t(cell_of(q)) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t j = 0; j < prev.size(); ++j) order[std::size_t(fill[std::size_t(cell_of(prev[j]))]++)] = int(j);
    for (std::size_t i = 0; i < cur.size(); ++i) {
        const int cx = int(cur[i].x / radius_), cy = int(cur[i].y / radius_);
        for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, gh - 1); ++gy)
            for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, gw - 1); ++gx) {
                const int c = (cur[i].level * gh + gy) * gw + gx;
                for (int k = start[std::size_t(c)]; k < start[std::size_t(c) + 1]; ++k) {
                    const int j = order[std::size_t(k)];
                    const double dx = prev[j].x - cur[i].x, dy = prev[j].y - cur[i].y;
                    if (dx * dx + dy * dy > radius_ * radius_) continue;
                    const int d = distance(cur[i].d, prev[j].d);
                    if (d < best_cur[i] || (d == best_cur[i] && j < arg_cur[i])) best_cur[i] = d, arg_cur[i] = j;
                    if (d < best_prev[j] || (d == best_prev[j] && int(i) < arg_prev[j]))
                        best_prev[j] = d, arg_prev[j] = int(i);
                }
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
