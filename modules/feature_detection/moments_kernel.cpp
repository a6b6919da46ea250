#include "modules/feature_detection/moments_kernel.hpp"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace orbvp {

Moments disc_moments(const GrayImage& img, int x, int y) { return disc_moments(img.row(y) + x, img.width); }

#ifdef __SSE2__
namespace {

// Per disc row v and half (0: u = -15..0, 1: u = 0..15) the 16-bit weights of each pixel: u
// for m10 and v for m01, 0 outside the disc (and for m01 at u = 0 of the right half, which the
// left half counts). Every product and pair sum fits the multiply-add's 16 x 16 -> 32 bits.
struct DiscWeights {
    alignas(16) std::int16_t m10[kPatchRadius + 1][2][16];
    alignas(16) std::int16_t m01[kPatchRadius + 1][2][16];
};

constexpr DiscWeights make_disc_weights() {
    DiscWeights w{};
    for (int v = 0; v <= kPatchRadius; ++v)
        for (int half = 0; half < 2; ++half)
            for (int j = 0; j < 16; ++j) {
                const int u = half ? j : j - kPatchRadius, r = kDiscHalfWidth[v];
                const bool in = u >= -r && u <= r;
                w.m10[v][half][j] = std::int16_t(in ? u : 0);
                w.m01[v][half][j] = std::int16_t(in && !(half && u == 0) ? v : 0);
            }
    return w;
}

constexpr DiscWeights kDiscWeights = make_disc_weights();

}  // namespace
#endif

Moments disc_moments(const std::uint8_t* c, int stride) {
#ifdef __SSE2__
    // The disc as two 16-pixel halves per row (all loads stay inside x +- 15), each weighted
    // by multiply-adds: the same integer sums as the loop below, sixteen pixels at a time.
    const __m128i zero = _mm_setzero_si128();
    auto load = [](const std::uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); };
    auto weighted = [](__m128i lo, __m128i hi, const std::int16_t* w) {
        return _mm_add_epi32(_mm_madd_epi16(lo, _mm_load_si128(reinterpret_cast<const __m128i*>(w))),
                             _mm_madd_epi16(hi, _mm_load_si128(reinterpret_cast<const __m128i*>(w + 8))));
    };
    __m128i m10 = zero, m01 = zero;
    for (int half = 0; half < 2; ++half) {
        const std::uint8_t* q = c - (half ? 0 : kPatchRadius);
        const __m128i mid = load(q);
        m10 = _mm_add_epi32(
            m10, weighted(_mm_unpacklo_epi8(mid, zero), _mm_unpackhi_epi8(mid, zero), kDiscWeights.m10[0][half]));
        for (int v = 1; v <= kPatchRadius; ++v) {
            const __m128i below = load(q + v * stride), above = load(q - v * stride);
            const __m128i bl = _mm_unpacklo_epi8(below, zero), bh = _mm_unpackhi_epi8(below, zero);
            const __m128i al = _mm_unpacklo_epi8(above, zero), ah = _mm_unpackhi_epi8(above, zero);
            m10 = _mm_add_epi32(m10, weighted(_mm_add_epi16(bl, al), _mm_add_epi16(bh, ah), kDiscWeights.m10[v][half]));
            m01 = _mm_add_epi32(m01, weighted(_mm_sub_epi16(bl, al), _mm_sub_epi16(bh, ah), kDiscWeights.m01[v][half]));
        }
    }
    // Sum the four lanes of each.
    const __m128i s10 = _mm_add_epi32(m10, _mm_shuffle_epi32(m10, _MM_SHUFFLE(1, 0, 3, 2)));
    const __m128i s01 = _mm_add_epi32(m01, _mm_shuffle_epi32(m01, _MM_SHUFFLE(1, 0, 3, 2)));
    return {_mm_cvtsi128_si32(_mm_add_epi32(s10, _mm_shuffle_epi32(s10, _MM_SHUFFLE(2, 3, 0, 1)))),
            _mm_cvtsi128_si32(_mm_add_epi32(s01, _mm_shuffle_epi32(s01, _MM_SHUFFLE(2, 3, 0, 1))))};
#else
    std::int32_t m10 = 0, m01 = 0;
    for (int u = -kPatchRadius; u <= kPatchRadius; ++u) m10 += u * c[u];
    for (int v = 1; v <= kPatchRadius; ++v) {
        const int r = kDiscHalfWidth[v];
        std::int32_t vsum = 0;
        for (int u = -r; u <= r; ++u) {
            const int below = c[u + v * stride], above = c[u - v * stride];
            vsum += below - above;
            m10 += u * (below + above);
        }
        m01 += v * vsum;
    }
    return {m10, m01};
#endif
}

int disc_pixel_count() {
    int n = 2 * kPatchRadius + 1;
    for (int v = 1; v <= kPatchRadius; ++v) n += 2 * (2 * kDiscHalfWidth[v] + 1);
    return n;
}

}  // namespace orbvp
