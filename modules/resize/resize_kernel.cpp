#include "modules/resize/resize_kernel.hpp"
#include "modules/common/simd_clones.hpp"

#include <cmath>

namespace orbvp {
namespace {

std::vector<ResizeTap> exact_taps(int src, int dst) {
    // OpenCV: inv_scale = dst/src in double, scale = 1/inv_scale, fval = scale*(d+0.5)-0.5.
    const double scale = 1.0 / (double(dst) / double(src));
    std::vector<ResizeTap> taps(dst);
    for (int d = 0; d < dst; ++d) {
        double f = scale * (d + 0.5) - 0.5;
        int i = int(std::floor(f));
        double frac = f - i;
        if (i < 0) { i = 0; frac = 0; }
        if (i >= src - 1) { i = src - 1; frac = 0; }
        int w1 = int(std::lrint(frac * 256.0));
        taps[d] = {i, std::min(i + 1, src - 1), w1};
    }
    return taps;
}

std::vector<ResizeTap> step_taps(int src, int dst, double nominal_scale) {
    // Q16 accumulator: position of output d's centre in source pixels, truncated weights.
    const std::int64_t step = std::llround(nominal_scale * 65536.0);
    std::vector<ResizeTap> taps(dst);
    for (int d = 0; d < dst; ++d) {
        std::int64_t pos = step * d + step / 2 - 32768;
        if (pos < 0) pos = 0;
        int i = int(pos >> 16);
        int w1 = int((pos >> 8) & 0xFF);
        if (i >= src - 1) { i = src - 1; w1 = 0; }
        taps[d] = {i, std::min(i + 1, src - 1), w1};
    }
    return taps;
}

}  // namespace

BilinearResizer::BilinearResizer(int src_w, int src_h, int dst_w, int dst_h, ResizeRule rule, double nominal_scale) {
    if (rule == ResizeRule::LinearExact) {
        x_taps_ = exact_taps(src_w, dst_w);
        y_taps_ = exact_taps(src_h, dst_h);
    } else {
        x_taps_ = step_taps(src_w, dst_w, nominal_scale);
        y_taps_ = step_taps(src_h, dst_h, nominal_scale);
    }
    vertical_.resize(src_w);
}

ORBVP_SIMD_CLONES
void BilinearResizer::output_row(int dy, const std::uint8_t* r0, const std::uint8_t* r1, std::uint8_t* out) const {
    // The vertical blend first, over the whole source line (a vector loop), then the
    // horizontal one: v0 (w0 a + w1 b) + v1 (w0 c + w1 d) = w0 (v0 a + v1 c) + w1 (v0 b + v1 d),
    // exact in integers (no rounding before the final Q16), so the bits are those of
    // horizontal-then-vertical, with half the gathers.
    const std::uint32_t v1 = std::uint32_t(y_taps_[dy].weight1), v0 = 256 - v1;
    std::uint16_t* __restrict col = vertical_.data();
    const int src_w = int(vertical_.size());
    for (int x = 0; x < src_w; ++x) col[x] = std::uint16_t(v0 * r0[x] + v1 * r1[x]);  // Q8, <= 65280
    const int w = dst_width();
    for (int dx = 0; dx < w; ++dx) {
        const ResizeTap& t = x_taps_[dx];
        const std::uint32_t acc = std::uint32_t(256 - t.weight1) * col[t.index0] + std::uint32_t(t.weight1) * col[t.index1];
        const std::uint32_t p = (acc + (1u << 15)) >> 16;  // Q16
        out[dx] = std::uint8_t(p > 255 ? 255 : p);
    }
}

GrayImage BilinearResizer::resize(const GrayImage& src) const {
    GrayImage dst(dst_width(), dst_height());
    for (int dy = 0; dy < dst.height; ++dy) {
        const ResizeTap& t = y_taps_[dy];
        output_row(dy, src.row(t.index0), src.row(t.index1), dst.row(dy));
    }
    return dst;
}

std::vector<LevelSize> pyramid_sizes(int width, int height, int levels, double scale) {
    std::vector<LevelSize> sizes;
    for (int k = 0; k < levels; ++k) {
        const float s = float(std::pow(double(float(scale)), double(k)));
        sizes.push_back({int(std::lrint(float(width) / s)), int(std::lrint(float(height) / s))});
    }
    return sizes;
}

}  // namespace orbvp
