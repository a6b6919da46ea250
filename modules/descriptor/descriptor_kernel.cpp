#include "modules/descriptor/descriptor_kernel.hpp"

namespace orbvp {

RotatedPattern rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense) {
    const std::int64_t c = sc.cos_q, s = sense == RotationSense::Steer ? sc.sin_q : -std::int64_t(sc.sin_q);
    const std::int64_t half = std::int64_t(1) << (frac_bits - 1);
    auto rot = [&](int x, int y) {
        return PixelOffset{int((x * c - y * s + half) >> frac_bits), int((x * s + y * c + half) >> frac_bits)};
    };
    RotatedPattern out;
    out.reserve(2 * p.size());
    for (const auto& q : p) {
        out.push_back(rot(q.x1, q.y1));
        out.push_back(rot(q.x2, q.y2));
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
