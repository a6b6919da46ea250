#include "modules/common/simd_clones.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>

#ifdef ORBVP_TARGET_DISPATCH
#include <immintrin.h>
#endif

namespace orbvp {

RotatedPattern rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense) {
    RotatedPattern out;
    rotate_pattern(p, sc, frac_bits, sense, out);
    return out;
}

namespace {

#ifdef ORBVP_TARGET_DISPATCH
// Eight points a step with AVX2's 16-bit multiply-add: a point (x, y) and the pairs (c, -s),
// (s, c) give x c - y s and x s + y c in one instruction each, exact in 32 bits, as the scalar
// loop computes them. Needs c, s and -s in 16 bits (orientation.frac_bits <= 14; the default
// is 14) and coordinates in 16 bits (|coordinate| <= 15). Returns the pairs it did (a multiple
// of 4); the caller does the rest.
__attribute__((target("avx2"))) std::size_t rotate_avx2(const PointPair* q, std::size_t pairs, std::int32_t c,
                                                        std::int32_t s, int frac_bits, PixelOffset* o) {
    const auto pair = [](std::int32_t lo, std::int32_t hi) {  // two 16-bit lanes of one 32-bit lane
        return std::int32_t(std::uint32_t(std::uint16_t(lo)) | std::uint32_t(std::uint16_t(hi)) << 16);
    };
    const __m256i for_dx = _mm256_set1_epi32(pair(c, -s)), for_dy = _mm256_set1_epi32(pair(s, c));
    const __m256i half = _mm256_set1_epi32(std::int32_t(1) << (frac_bits - 1));
    const __m128i shift = _mm_cvtsi32_si128(frac_bits);
    std::size_t i = 0;
    for (; i + 4 <= pairs; i += 4, o += 8) {
        // Two pairs (four points) per load; packing keeps 128-bit lanes: lane 0 holds points
        // 0, 1, 4, 5 and lane 1 points 2, 3, 6, 7, which the unpacks put back in order.
        const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q + i));
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q + i + 2));
        const __m256i xy = _mm256_packs_epi32(a, b);
        const __m256i dx = _mm256_sra_epi32(_mm256_add_epi32(_mm256_madd_epi16(xy, for_dx), half), shift);
        const __m256i dy = _mm256_sra_epi32(_mm256_add_epi32(_mm256_madd_epi16(xy, for_dy), half), shift);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(o), _mm256_unpacklo_epi32(dx, dy));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(o + 4), _mm256_unpackhi_epi32(dx, dy));
    }
    return i;
}

bool fits_16_bits(std::int32_t v) { return v >= -32767 && v <= 32767; }
#endif

}  // namespace

void rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense, RotatedPattern& out) {
    // |coordinate| <= 15 (load_pattern and the generator enforce it) and |sin|, |cos| <= 2^20
    // (orientation.frac_bits <= 20): every product and sum fits in 32 bits.
    static_assert(sizeof(PointPair) == 4 * sizeof(int) && sizeof(PixelOffset) == 2 * sizeof(int));
    const std::int32_t c = sc.cos_q, s = sense == RotationSense::Steer ? sc.sin_q : -sc.sin_q;
    const std::int32_t half = std::int32_t(1) << (frac_bits - 1);
    // Filled by index into a buffer the caller reuses: this runs 512 times per feature.
    out.resize(2 * p.size());
    PixelOffset* o = out.data();
    std::size_t i = 0;
#ifdef ORBVP_TARGET_DISPATCH
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2 && fits_16_bits(c) && fits_16_bits(s)) {
        i = rotate_avx2(p.data(), p.size(), c, s, frac_bits, o);
        o += 2 * i;
    }
#endif
    for (; i < p.size(); ++i) {
        const PointPair& q = p[i];
        *o++ = {(q.x1 * c - q.y1 * s + half) >> frac_bits, (q.x1 * s + q.y1 * c + half) >> frac_bits};
        *o++ = {(q.x2 * c - q.y2 * s + half) >> frac_bits, (q.x2 * s + q.y2 * c + half) >> frac_bits};
    }
}

Descriptor describe(const GrayImage& smoothed, int x, int y, const RotatedPattern& pts, BitPolarity polarity) {
    return describe(smoothed.row(y) + x, smoothed.width, pts, polarity,
                    smoothed.pixels.data() + smoothed.pixels.size());
}

namespace {

#ifdef ORBVP_TARGET_DISPATCH
// The tests eight at a time: the offsets (A0 B0 A1 B1 ...) split into A's and B's, each pixel
// read with a 32-bit gather (its byte and the three after it, which the caller made sure are
// readable) and masked, and the eight comparisons' signs are the byte. Paper polarity is
// I(A) >= I(B), that is not I(B) > I(A); OpenCV's is I(B) > I(A).
__attribute__((target("avx2"))) Descriptor tests_avx2(const std::uint8_t* c, const int* off, BitPolarity polarity) {
    Descriptor d{};
    const int* base = reinterpret_cast<const int*>(c);
    const __m256i low8 = _mm256_set1_epi32(0xFF), evens_first = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    const unsigned flip = polarity == BitPolarity::Paper ? 0xFFu : 0u;
    for (std::size_t b = 0; b < d.size(); ++b) {
        const __m256i lo = _mm256_permutevar8x32_epi32(
            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(off + 16 * b)), evens_first);
        const __m256i hi = _mm256_permutevar8x32_epi32(
            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(off + 16 * b + 8)), evens_first);
        const __m256i a =
            _mm256_and_si256(_mm256_i32gather_epi32(base, _mm256_permute2x128_si256(lo, hi, 0x20), 1), low8);
        const __m256i bb =
            _mm256_and_si256(_mm256_i32gather_epi32(base, _mm256_permute2x128_si256(lo, hi, 0x31), 1), low8);
        const unsigned b_greater = unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(bb, a))));
        d[b] = std::uint8_t(b_greater ^ flip);
    }
    return d;
}
#endif

}  // namespace

ORBVP_SIMD_CLONES
Descriptor describe(const std::uint8_t* c, int stride, const RotatedPattern& pts, BitPolarity polarity,
                    [[maybe_unused]] const std::uint8_t* end) {  // unused where nothing gathers
    Descriptor d{};
    const std::size_t n = std::min<std::size_t>(pts.size() / 2, kDescriptorBits);
    // Addresses first (a vector loop), then the tests, eight to a byte, each byte's bits
    // gathered in a register and stored once (a read-modify-write per bit would chain every
    // test through memory). Pairs past the pattern's n test the centre against itself and
    // are cleared after.
    int off[2 * kDescriptorBits];
    [[maybe_unused]] int reach = 0;  // the largest offset
    for (std::size_t k = 0; k < 2 * n; ++k) {
        off[k] = pts[k].dy * stride + pts[k].dx;
        reach = std::max(reach, off[k]);
    }
    std::fill(off + 2 * n, std::end(off), 0);
#ifdef ORBVP_TARGET_DISPATCH
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2 && end && end - c >= std::ptrdiff_t(reach) + 4) {
        d = tests_avx2(c, off, polarity);
    } else
#endif
    {
        const unsigned flip = polarity == BitPolarity::Paper ? 0u : 0xFFu;
        for (std::size_t b = 0; b < d.size(); ++b) {
            const int* o = off + 16 * b;
            unsigned byte = 0;
            for (int j = 0; j < 8; ++j) byte |= unsigned(c[o[2 * j]] >= c[o[2 * j + 1]]) << j;
            d[b] = std::uint8_t(byte ^ flip);
        }
    }
    for (std::size_t i = n; i < kDescriptorBits; ++i) d[i >> 3] &= std::uint8_t(~(1u << (i & 7)));
    return d;
}

}  // namespace orbvp
