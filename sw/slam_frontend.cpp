#include "sw/slam_frontend.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "modules/common/simd_clones.hpp"

#if defined(__ARM_NEON)
#include <arm_neon.h>
#endif

namespace orbvp::sw {

namespace {
// A SWAR bit count: baseline x86-64 has no popcount instruction (__builtin_popcountll would be
// a library call); GCC recognises the idiom and emits popcnt in track()'s AVX2 clone.
inline int bit_count(std::uint64_t v) {
    v = v - ((v >> 1) & 0x5555555555555555ull);
    v = (v & 0x3333333333333333ull) + ((v >> 2) & 0x3333333333333333ull);
    v = (v + (v >> 4)) & 0x0F0F0F0F0F0F0F0Full;
    return int((v * 0x0101010101010101ull) >> 56);
}

inline int distance(const std::uint64_t* a, const std::uint64_t* b) {
#if defined(__ARM_NEON)
    // On the ARM (the firmware of cpu.model=iss, a Linux build on the chip): NEON's VCNT, a
    // byte-wise bit count, summed by pairwise adds; 15 instructions for the 256 bits.
    const auto* pa = reinterpret_cast<const std::uint8_t*>(a);
    const auto* pb = reinterpret_cast<const std::uint8_t*>(b);
    const uint8x16_t lo = vcntq_u8(veorq_u8(vld1q_u8(pa), vld1q_u8(pb)));
    const uint8x16_t hi = vcntq_u8(veorq_u8(vld1q_u8(pa + 16), vld1q_u8(pb + 16)));
    const uint64x2_t sum = vpaddlq_u32(vpaddlq_u16(vpaddlq_u8(vaddq_u8(lo, hi))));
    return int(vgetq_lane_u64(sum, 0) + vgetq_lane_u64(sum, 1));
#else
    return bit_count(a[0] ^ b[0]) + bit_count(a[1] ^ b[1]) + bit_count(a[2] ^ b[2]) + bit_count(a[3] ^ b[3]);
#endif
}
}  // namespace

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

ORBVP_SIMD_CLONES
TrackingResult SlamFrontend::track(const std::vector<Feature>& features) {
    TrackingResult r;
    r.features = int(features.size());
    std::vector<Point> cur = to_points(features);
    const std::vector<Point>& prev = previous_;  // sorted by grid cell (see the end)
    constexpr int kNone = std::numeric_limits<int>::max();
    std::vector<int> best_cur(cur.size(), kNone), best_prev(prev.size(), kNone);
    std::vector<int> arg_cur(cur.size(), -1), arg_prev(prev.size(), -1);
    // Cells of radius size, ordered by (level, row, column): a feature's window touches three
    // cells in each of three rows, and the three of a row are one contiguous run of `prev`.
    // Ties go to the lowest index, so the result does not depend on the visiting order.
    const double r2 = radius_ * radius_;
    for (std::size_t i = 0; i < cur.size(); ++i) {
        const Point& p = cur[i];
        const int cx = int(p.x / radius_), cy = int(p.y / radius_);
        for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, grid_h_ - 1); ++gy) {
            const int lo = std::max(cx - 1, 0), hi = std::min(cx + 1, grid_w_ - 1);
            if (lo > hi) continue;
            const std::size_t row = std::size_t(p.level * grid_h_ + gy) * grid_w_;
            for (int k = cell_start_[row + lo]; k < cell_start_[row + hi + 1]; ++k) {
                const Point& q = prev[std::size_t(k)];
                const double dx = q.x - p.x, dy = q.y - p.y;
                if (dx * dx + dy * dy > r2) continue;
                const int d = distance(p.d, q.d);
                ++r.distances;
                if (d < best_cur[i] || (d == best_cur[i] && k < arg_cur[i])) best_cur[i] = d, arg_cur[i] = k;
                if (d < best_prev[std::size_t(k)] ||
                    (d == best_prev[std::size_t(k)] && int(i) < arg_prev[std::size_t(k)]))
                    best_prev[std::size_t(k)] = d, arg_prev[std::size_t(k)] = int(i);
            }
        }
    }
    long long sum = 0;
    for (std::size_t i = 0; i < cur.size(); ++i) {
        const int k = arg_cur[i];
        if (k < 0 || best_cur[i] > max_distance_ || arg_prev[std::size_t(k)] != int(i)) continue;
        ++r.matches;
        sum += best_cur[i];
    }
    r.mean_distance = r.matches ? double(sum) / r.matches : 0;
    keep_as_previous(std::move(cur));
    return r;
}

void SlamFrontend::keep_as_previous(std::vector<Point> pts) {
    // Counting sort into the cell order, stable, so equal cells keep the feature order.
    double max_x = 0, max_y = 0;
    for (const auto& q : pts) max_x = std::max(max_x, q.x), max_y = std::max(max_y, q.y);
    grid_w_ = int(max_x / radius_) + 1;
    grid_h_ = int(max_y / radius_) + 1;
    auto cell_of = [&](const Point& q) {
        return std::size_t(q.level * grid_h_ + int(q.y / radius_)) * grid_w_ + std::size_t(q.x / radius_);
    };
    cell_start_.assign(std::size_t(grid_w_) * grid_h_ * scale_.size() + 1, 0);
    for (const auto& q : pts) ++cell_start_[cell_of(q) + 1];
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    previous_.resize(pts.size());
    for (const auto& q : pts) previous_[std::size_t(fill[cell_of(q)]++)] = q;
}

}  // namespace orbvp::sw
