#include "modules/descriptor/descriptor_kernel.hpp"

#include <algorithm>
#include <cstdlib>

namespace orbvp {

RotatedPattern rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense) {
    const std::int64_t c = sc.cos_q, s = sense == RotationSense::Steer ? sc.sin_q : -std::int64_t(sc.sin_q);
    const std::int64_t half = std::int64_t(1) << (frac_bits - 1);
    // Sized once and filled by index (no push_back): this loop runs 512 times per feature.
    RotatedPattern out(2 * p.size());
    PixelOffset* o = out.data();
    const std::size_t n = p.size();
    int reach = 0;  // largest |coordinate|: 32-bit products suffice for every real pattern
    for (const auto& q : p) reach = std::max({reach, std::abs(q.x1), std::abs(q.y1), std::abs(q.x2), std::abs(q.y2)});
    const std::int64_t bound = std::int64_t(2) * reach * std::max(std::llabs(c), std::llabs(s)) + half;
    if (bound < (std::int64_t(1) << 31)) {
        const std::int32_t c32 = std::int32_t(c), s32 = std::int32_t(s), h32 = std::int32_t(half);
        for (std::size_t i = 0; i < n; ++i) {
            const PointPair& q = p[i];
            o[2 * i] = {(q.x1 * c32 - q.y1 * s32 + h32) >> frac_bits, (q.x1 * s32 + q.y1 * c32 + h32) >> frac_bits};
            o[2 * i + 1] = {(q.x2 * c32 - q.y2 * s32 + h32) >> frac_bits, (q.x2 * s32 + q.y2 * c32 + h32) >> frac_bits};
        }
        return out;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const PointPair& q = p[i];
        o[2 * i] = {int((q.x1 * c - q.y1 * s + half) >> frac_bits), int((q.x1 * s + q.y1 * c + half) >> frac_bits)};
        o[2 * i + 1] = {int((q.x2 * c - q.y2 * s + half) >> frac_bits), int((q.x2 * s + q.y2 * c + half) >> frac_bits)};
    }
    return out;
}

Descriptor describe(const GrayImage& smoothed, int x, int y, const RotatedPattern& pts, BitPolarity polarity) {
    return describe(smoothed.row(y) + x, smoothed.width, pts, polarity);
}

Descriptor describe(const std::uint8_t* c, int stride, const RotatedPattern& pts, BitPolarity polarity) {
    Descriptor d{};
    const std::size_t n = pts.size() / 2;
    for (std::size_t i = 0; i < n; ++i) {
        const PixelOffset a = pts[2 * i], b = pts[2 * i + 1];
        const int ia = c[a.dy * stride + a.dx], ib = c[b.dy * stride + b.dx];
        const bool bit = polarity == BitPolarity::Paper ? ia >= ib : ia < ib;
        d[i >> 3] |= std::uint8_t(bit) << (i & 7);
    }
    return d;
}

}  // namespace orbvp
