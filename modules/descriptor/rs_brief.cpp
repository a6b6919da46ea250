#include "modules/descriptor/rs_brief.hpp"

#include <cmath>
#include <cstdlib>

namespace orbvp {

BriefPattern rs_brief_pattern(std::uint32_t seed) {
    std::vector<PointPair> base;
    for (const PointPair& q : gaussian_pattern(seed, PatternRegion::Disc)) {
        const auto inside = [](int x, int y) { return x * x + y * y <= 14 * 14; };
        const int dx = q.x1 - q.x2, dy = q.y1 - q.y2;
        if (inside(q.x1, q.y1) && inside(q.x2, q.y2) && dx * dx + dy * dy >= 4) base.push_back(q);
        if (int(base.size()) == kRsBriefGroups) break;
    }
    BriefPattern p;
    for (const PointPair& q : base)
        for (int k = 0; k < kRsBriefAngles; ++k) {
            const double a = 2.0 * M_PI * k / kRsBriefAngles, c = std::cos(a), s = std::sin(a);
            const auto turn = [&](int x, int y, int& ox, int& oy) {
                ox = int(std::lround(x * c - y * s));
                oy = int(std::lround(x * s + y * c));
            };
            PointPair r;
            turn(q.x1, q.y1, r.x1, r.y1);
            turn(q.x2, q.y2, r.x2, r.y2);
            p.push_back(r);
        }
    return p;
}

int angle_bin(const SinCos& sc) {
    std::int64_t x = std::llabs(sc.cos_q), y = std::llabs(sc.sin_q);
    const bool swapped = y > x;
    if (swapped) std::swap(x, y);
    int a = 0;
    for (const std::int64_t t : kRsBriefTanQ16) a += (y << 16) > x * t;
    if (swapped) a = 8 - a;  // the octant above the diagonal
    const bool left = sc.cos_q < 0, below = sc.sin_q < 0;
    const int m = left ? (below ? 16 + a : 16 - a) : (below ? 32 - a : a);
    return m % kRsBriefAngles;
}

Descriptor steer_bits(const Descriptor& d, int bin) {
    Descriptor out{};
    const unsigned m = unsigned(bin) % kRsBriefAngles;
    for (int g = 0; g < kRsBriefGroups; ++g) {
        std::uint32_t w = 0;
        for (int b = 0; b < 4; ++b) w |= std::uint32_t(d[std::size_t(4 * g + b)]) << (8 * b);
        w = m ? (w >> m) | (w << (32 - m)) : w;
        for (int b = 0; b < 4; ++b) out[std::size_t(4 * g + b)] = std::uint8_t(w >> (8 * b));
    }
    return out;
}

RotatedPattern fixed_points(const BriefPattern& p) {
    RotatedPattern out;
    for (const PointPair& q : p) {
        out.push_back({q.x1, q.y1});
        out.push_back({q.x2, q.y2});
    }
    return out;
}

}  // namespace orbvp
