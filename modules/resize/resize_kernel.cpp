#include "modules/common/simd_clones.hpp"
#include "modules/resize/resize_kernel.hpp"

#include <cmath>

#ifdef ORBVP_TARGET_DISPATCH
#include <immintrin.h>
#endif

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
        if (i < 0) {
            i = 0;
            frac = 0;
        }
        if (i >= src - 1) {
            i = src - 1;
            frac = 0;
        }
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
        if (i >= src - 1) {
            i = src - 1;
            w1 = 0;
        }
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
    src_width_ = src_w;
    vertical_.assign(std::size_t(src_w) + 1, 0);
    for (const ResizeTap& t : x_taps_) {
        x_index0_.push_back(t.index0);
        x_weight0_.push_back(256 - t.weight1);
        x_weight1_.push_back(t.weight1);
        if (t.index1 != t.index0 + 1 && t.weight1 != 0) adjacent_taps_ = false;
    }
}

#ifdef ORBVP_TARGET_DISPATCH
namespace {

// The horizontal blend of eight output pixels a step: one 32-bit gather per pixel brings
// samples index0 and index0 + 1, each weighted and rounded to Q16 as the scalar loop does.
// Returns the pixels it did (a multiple of 8).
__attribute__((target("avx2"))) int horizontal_avx2(const std::uint16_t* col, const std::int32_t* index0,
                                                    const std::int32_t* weight0, const std::int32_t* weight1, int w,
                                                    std::uint8_t* out) {
    const __m256i low16 = _mm256_set1_epi32(0xFFFF), round = _mm256_set1_epi32(1 << 15);
    const int* base = reinterpret_cast<const int*>(col);
    int dx = 0;
    for (; dx + 8 <= w; dx += 8) {
        const __m256i i0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index0 + dx));
        const __m256i pair = _mm256_i32gather_epi32(base, i0, 2);  // col[i0] | col[i0 + 1] << 16
        const __m256i a = _mm256_and_si256(pair, low16), b = _mm256_srli_epi32(pair, 16);
        const __m256i acc =
            _mm256_add_epi32(_mm256_mullo_epi32(a, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(weight0 + dx))),
                             _mm256_mullo_epi32(b, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(weight1 + dx))));
        const __m256i p = _mm256_srli_epi32(_mm256_add_epi32(acc, round), 16);
        const __m128i words = _mm_packus_epi32(_mm256_castsi256_si128(p), _mm256_extracti128_si256(p, 1));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(out + dx),
                         _mm_packus_epi16(words, words));  // saturates as p > 255 ? 255 : p
    }
    return dx;
}

}  // namespace
#endif

ORBVP_SIMD_CLONES
void BilinearResizer::output_row(int dy, const std::uint8_t* r0, const std::uint8_t* r1, std::uint8_t* out) const {
    // The vertical blend first, over the whole source line (a vector loop), then the
    // horizontal one: v0 (w0 a + w1 b) + v1 (w0 c + w1 d) = w0 (v0 a + v1 c) + w1 (v0 b + v1 d),
    // exact in integers (no rounding before the final Q16), so the bits are those of
    // horizontal-then-vertical, with half the gathers.
    const std::uint32_t v1 = std::uint32_t(y_taps_[dy].weight1), v0 = 256 - v1;
    std::uint16_t* __restrict col = vertical_.data();
    const int src_w = src_width_;
    for (int x = 0; x < src_w; ++x) col[x] = std::uint16_t(v0 * r0[x] + v1 * r1[x]);  // Q8, <= 65280
    const int w = dst_width();
    int dx = 0;
#ifdef ORBVP_TARGET_DISPATCH
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2 && adjacent_taps_)
        dx = horizontal_avx2(col, x_index0_.data(), x_weight0_.data(), x_weight1_.data(), w, out);
#endif
    for (; dx < w; ++dx) {
        const ResizeTap& t = x_taps_[dx];
        const std::uint32_t acc =
            std::uint32_t(256 - t.weight1) * col[t.index0] + std::uint32_t(t.weight1) * col[t.index1];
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
