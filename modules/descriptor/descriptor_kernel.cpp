#include "modules/descriptor/descriptor_kernel.hpp"
#include "modules/common/simd_clones.hpp"

#include <algorithm>
#include <iterator>

namespace orbvp {

RotatedPattern rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense) {
    RotatedPattern out;
    rotate_pattern(p, sc, frac_bits, sense, out);
    return out;
}

ORBVP_SIMD_CLONES
void rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense, RotatedPattern& out) {
    // |coordinate| <= 15 (load_pattern and the generator enforce it) and |sin|, |cos| <= 2^20
    // (orientation.frac_bits <= 20): every product and sum fits in 32 bits.
    const std::int32_t c = sc.cos_q, s = sense == RotationSense::Steer ? sc.sin_q : -sc.sin_q;
    const std::int32_t half = std::int32_t(1) << (frac_bits - 1);
    // Filled by index into a buffer the caller reuses: this runs 512 times per feature.
    out.resize(2 * p.size());
    PixelOffset* o = out.data();
    for (const PointPair& q : p) {
        *o++ = {(q.x1 * c - q.y1 * s + half) >> frac_bits, (q.x1 * s + q.y1 * c + half) >> frac_bits};
        *o++ = {(q.x2 * c - q.y2 * s + half) >> frac_bits, (q.x2 * s + q.y2 * c + half) >> frac_bits};
    }
}

Descriptor describe(const GrayImage& smoothed, int x, int y, const RotatedPattern& pts, BitPolarity polarity) {
    return describe(smoothed.row(y) + x, smoothed.width, pts, polarity);
}

ORBVP_SIMD_CLONES
Descriptor describe(const std::uint8_t* c, int stride, const RotatedPattern& pts, BitPolarity polarity) {
    Descriptor d{};
    const std::size_t n = std::min<std::size_t>(pts.size() / 2, kDescriptorBits);
    // Addresses first (a vector loop), then the tests, eight to a byte, each byte's bits
    // gathered in a register and stored once (a read-modify-write per bit would chain every
    // test through memory). Pairs past the pattern's n test the centre against itself and
    // are cleared after.
    int off[2 * kDescriptorBits];
    for (std::size_t k = 0; k < 2 * n; ++k) off[k] = pts[k].dy * stride + pts[k].dx;
    std::fill(off + 2 * n, std::end(off), 0);
    const unsigned flip = polarity == BitPolarity::Paper ? 0u : 0xFFu;
    for (std::size_t b = 0; b < d.size(); ++b) {
        const int* o = off + 16 * b;
        unsigned byte = 0;
        for (int j = 0; j < 8; ++j) byte |= unsigned(c[o[2 * j]] >= c[o[2 * j + 1]]) << j;
        d[b] = std::uint8_t(byte ^ flip);
    }
    for (std::size_t i = n; i < kDescriptorBits; ++i) d[i >> 3] &= std::uint8_t(~(1u << (i & 7)));
    return d;
}

}  // namespace orbvp
