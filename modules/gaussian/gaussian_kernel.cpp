#include "modules/common/simd_clones.hpp"
#include "modules/gaussian/gaussian_kernel.hpp"

#include <vector>

namespace orbvp {
namespace {

int reflect101(int i, int n) {
    if (n == 1) return 0;
    while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
    return i;
}

}  // namespace

GaussianFilter::GaussianFilter(GaussianCoefficients c) {
    taps_ = c == GaussianCoefficients::Exact256 ? std::array<std::uint16_t, 7>{18, 34, 48, 56, 48, 34, 18}
                                                : std::array<std::uint16_t, 7>{18, 34, 49, 55, 49, 34, 18};
}

int GaussianFilter::source_line(int y, int j, int height) { return reflect101(y + j - kGaussianRadius, height); }

ORBVP_SIMD_CLONES
void GaussianFilter::horizontal(const std::uint8_t* r, int w, std::uint16_t* out) const {
    const auto& k = taps_;
    auto tap = [&](int x, int j) { return std::uint32_t(k[j]) * r[reflect101(x + j - kGaussianRadius, w)]; };
    const int inner0 = std::min(kGaussianRadius, w), inner1 = std::max(w - kGaussianRadius, inner0);
    for (int x = 0; x < inner0; ++x) {
        std::uint32_t s = 0;
        for (int j = 0; j < kGaussianTaps; ++j) s += tap(x, j);
        out[x] = std::uint16_t(s);
    }
    for (int x = inner0; x < inner1; ++x) {  // no reflection needed: the hot loop
        const std::uint8_t* p = r + x - kGaussianRadius;
        out[x] = std::uint16_t(k[0] * (p[0] + p[6]) + k[1] * (p[1] + p[5]) + k[2] * (p[2] + p[4]) + k[3] * p[3]);
    }
    for (int x = inner1; x < w; ++x) {
        std::uint32_t s = 0;
        for (int j = 0; j < kGaussianTaps; ++j) s += tap(x, j);
        out[x] = std::uint16_t(s);
    }
}

ORBVP_SIMD_CLONES
void GaussianFilter::vertical(const std::uint16_t* const l[kGaussianTaps], int width, std::uint8_t* out) const {
    const std::uint32_t k0 = taps_[0], k1 = taps_[1], k2 = taps_[2], k3 = taps_[3];
    // Unaliased locals so that the loop vectorises.
    const std::uint16_t* __restrict l0 = l[0], * __restrict l1 = l[1], * __restrict l2 = l[2], * __restrict l3 = l[3], * __restrict l4 = l[4], * __restrict l5 = l[5], * __restrict l6 = l[6];
    std::uint8_t* __restrict o = out;
    for (int x = 0; x < width; ++x) {
        const std::uint32_t s = k0 * (std::uint32_t(l0[x]) + l6[x]) + k1 * (std::uint32_t(l1[x]) + l5[x]) +
                                k2 * (std::uint32_t(l2[x]) + l4[x]) + k3 * std::uint32_t(l3[x]);
        const std::uint32_t v = (s + (1u << 15)) >> 16;
        o[x] = std::uint8_t(v > 255 ? 255 : v);
    }
}

GrayImage GaussianFilter::smooth(const GrayImage& src) const {
    GrayImage dst(src.width, src.height);
    const int w = src.width, h = src.height;
    // The horizontal pass of every line once, then the vertical pass: same arithmetic as the
    // streaming LB2/RB2 pipeline, without recomputing lines.
    std::vector<std::uint16_t> hbuf(std::size_t(w) * h);
    for (int y = 0; y < h; ++y) horizontal(src, y, hbuf.data() + std::size_t(y) * w);
    const std::uint16_t* lines[kGaussianTaps];
    for (int y = 0; y < h; ++y) {
        for (int j = 0; j < kGaussianTaps; ++j) lines[j] = hbuf.data() + std::size_t(source_line(y, j, h)) * w;
        vertical(lines, w, dst.row(y));
    }
    return dst;
}

}  // namespace orbvp
