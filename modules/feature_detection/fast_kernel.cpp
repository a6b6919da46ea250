#include "modules/feature_detection/fast_kernel.hpp"

#include <algorithm>
#ifdef __SSE2__
#include <emmintrin.h>
#elif defined(__ARM_NEON)
#include <arm_neon.h>
#endif

namespace orbvp {
namespace {

// Bresenham circle of radius 3, clockwise from the top: (dx, dy). Ring order only matters for
// contiguity, so any rotation of it gives the same corners and scores.
constexpr int kRing[16][2] = {{0, 3},  {1, 3},   {2, 2},   {3, 1},   {3, 0},  {3, -1}, {2, -2}, {1, -3},
                              {0, -3}, {-1, -3}, {-2, -2}, {-3, -1}, {-3, 0}, {-3, 1}, {-2, 2}, {-1, 3}};

void ring_offsets(int stride, int* out) {
    for (int k = 0; k < 25; ++k) out[k] = kRing[k % 16][0] + kRing[k % 16][1] * stride;
}

}  // namespace

FastDetector::FastDetector(int threshold) : threshold_(std::clamp(threshold, 0, 255)) {}

int FastDetector::corner_score(const std::uint8_t* p, const int* ofs, int threshold) {
    // max over the 16 arcs of 9 of (min |difference| of one polarity), minus one: the largest
    // threshold that still passes (OpenCV's cornerScore<16>, in closed form).
    const int v = p[0];
#ifdef __SSE2__
    // Eight arcs per vector: lane j of pass k holds arc k+j (its inner pixels k+j+1..k+j+8,
    // then either end), as OpenCV's SSE2 cornerScore does; |difference| <= 255 fits 16 bits.
    alignas(16) std::int16_t d[32];
    for (int k = 0; k < 25; ++k) d[k] = std::int16_t(v - p[ofs[k]]);
    auto at = [&](int i) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(d + i)); };
    __m128i best = _mm_set1_epi16(std::int16_t(threshold + 1)), worst = _mm_set1_epi16(std::int16_t(-threshold - 1));
    for (int k = 0; k < 16; k += 8) {
        __m128i lo = at(k + 1), hi = lo;
        for (int j = 2; j < 9; ++j) {
            lo = _mm_min_epi16(lo, at(k + j));
            hi = _mm_max_epi16(hi, at(k + j));
        }
        for (int end : {k, k + 9}) {
            best = _mm_max_epi16(best, _mm_min_epi16(lo, at(end)));
            worst = _mm_min_epi16(worst, _mm_max_epi16(hi, at(end)));
        }
    }
    best = _mm_max_epi16(best, _mm_sub_epi16(_mm_setzero_si128(), worst));
    best = _mm_max_epi16(best, _mm_unpackhi_epi64(best, best));
    best = _mm_max_epi16(best, _mm_srli_si128(best, 4));
    best = _mm_max_epi16(best, _mm_srli_si128(best, 2));
    return std::int16_t(_mm_cvtsi128_si32(best)) - 1;
#else
    int d[25];
    for (int k = 0; k < 25; ++k) d[k] = v - p[ofs[k]];
    // Arcs k..k+8 and k+1..k+9 share the eight pixels k+1..k+8: one pass per even k.
    int best = threshold + 1;
    for (int k = 0; k < 16; k += 2) {
        int lo = d[k + 1], hi = d[k + 1];
        for (int j = 2; j < 9; ++j) {
            lo = std::min(lo, d[k + j]);
            hi = std::max(hi, d[k + j]);
        }
        best =
            std::max({best, std::min(lo, d[k]), std::min(lo, d[k + 9]), -std::max(hi, d[k]), -std::max(hi, d[k + 9])});
    }
    return best - 1;
#endif
}

void FastDetector::score_row(const GrayImage& img, int y, int* scores, FastActivity* act) const {
    if (y < 3 || y >= img.height - 3) {
        std::fill(scores, scores + img.width, 0);
        return;
    }
    score_line(img.row(y), img.width, scores, act);
}

#if defined(__SSE2__) || defined(__ARM_NEON)
#define ORBVP_FAST_BLOCKS 1
namespace {

// Sixteen unsigned bytes and the few operations the segment test needs, on x86's SSE2 or the
// ARM's NEON (the firmware of extractor.engine=arm): one segment test for both.
#ifdef __SSE2__
using Bytes = __m128i;
Bytes load(const std::uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); }
Bytes splat(int v) { return _mm_set1_epi8(char(v)); }
Bytes add_saturated(Bytes a, Bytes b) { return _mm_adds_epu8(a, b); }
Bytes sub_saturated(Bytes a, Bytes b) { return _mm_subs_epu8(a, b); }
Bytes at_most(Bytes a, Bytes b) { return _mm_cmpeq_epi8(_mm_subs_epu8(a, b), _mm_setzero_si128()); }  // 0xFF: a <= b
Bytes either(Bytes a, Bytes b) { return _mm_or_si128(a, b); }
Bytes both(Bytes a, Bytes b) { return _mm_and_si128(a, b); }
unsigned lane_mask(Bytes a) { return unsigned(_mm_movemask_epi8(a)); }  // bit i: lane i's top bit
// Sixteen scores from `s` set to 0.
void clear16(int* s) {
    for (int i = 0; i < 16; i += 4) _mm_storeu_si128(reinterpret_cast<__m128i*>(s + i), _mm_setzero_si128());
}
// Eight scores from `s` all 0.
bool zero8(const int* s) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 4));
    return _mm_movemask_epi8(_mm_cmpeq_epi32(_mm_or_si128(a, b), _mm_setzero_si128())) == 0xFFFF;
}
#else
using Bytes = uint8x16_t;
Bytes load(const std::uint8_t* p) { return vld1q_u8(p); }
Bytes splat(int v) { return vdupq_n_u8(std::uint8_t(v)); }
Bytes add_saturated(Bytes a, Bytes b) { return vqaddq_u8(a, b); }
Bytes sub_saturated(Bytes a, Bytes b) { return vqsubq_u8(a, b); }
Bytes at_most(Bytes a, Bytes b) { return vcleq_u8(a, b); }
Bytes either(Bytes a, Bytes b) { return vorrq_u8(a, b); }
Bytes both(Bytes a, Bytes b) { return vandq_u8(a, b); }
unsigned lane_mask(Bytes a) {  // lanes are 0 or 0xFF: each keeps its bit, three pairwise adds gather them
    const uint8x16_t bits = {1, 2, 4, 8, 16, 32, 64, 128, 1, 2, 4, 8, 16, 32, 64, 128};
    const uint8x16_t m = vandq_u8(a, bits);
    uint8x8_t p = vpadd_u8(vget_low_u8(m), vget_high_u8(m));
    p = vpadd_u8(p, p);
    p = vpadd_u8(p, p);
    return unsigned(vget_lane_u8(p, 0)) | unsigned(vget_lane_u8(p, 1)) << 8;
}
void clear16(int* s) {
    for (int i = 0; i < 16; i += 4) vst1q_s32(reinterpret_cast<std::int32_t*>(s + i), vdupq_n_s32(0));
}
bool zero8(const int* s) {
    const uint32x4_t o = vorrq_u32(vld1q_u32(reinterpret_cast<const std::uint32_t*>(s)),
                                   vld1q_u32(reinterpret_cast<const std::uint32_t*>(s + 4)));
    return vget_lane_u64(vreinterpret_u64_u32(vorr_u32(vget_low_u32(o), vget_high_u32(o))), 0) == 0;
}
#endif

// Set bits of a 16-bit lane mask (__builtin_popcount is a library call on baseline x86-64).
unsigned lanes(unsigned m) {
    m = m - ((m >> 1) & 0x5555u);
    m = (m & 0x3333u) + ((m >> 2) & 0x3333u);
    m = (m + (m >> 4)) & 0x0F0Fu;
    return (m + (m >> 8)) & 0x1Fu;
}

// Lanes where every arc of 9 contiguous ring pixels holds a pixel of `n` (n[k]: 0xFF where ring
// pixel k fails the polarity): no arc passes. Arc k..k+8 = k..k+3 | k+4..k+7 | k+8.
Bytes no_arc(const Bytes* n) {
    Bytes o2[16], o4[16];
    for (int k = 0; k < 16; ++k) o2[k] = either(n[k], n[(k + 1) & 15]);
    for (int k = 0; k < 16; ++k) o4[k] = either(o2[k], o2[(k + 2) & 15]);
    Bytes all = splat(0xFF);
    for (int k = 0; k < 16; ++k) all = both(all, either(either(o4[k], o4[(k + 4) & 15]), n[(k + 8) & 15]));
    return all;
}

// The segment test of 16 centres at a time, lane for lane the scalar test of score_line (same
// corners, scores and counters), from x = 3 while 16 centres fit; returns the first x left.
// Each block's 16 scores are cleared as it goes (one pass over the line, no separate fill).
// Per ring pixel k two masks: nb[k] (not brighter than v + t) and nd[k] (not darker than
// v - t). A polarity fails the opposite-pair test where a pair (k, k+8) has both pixels failing.
// The compass pairs 0/8 and 4/12 go first: where both polarities fail them for all 16
// centres (most of a frame) the other twelve ring pixels are never loaded.
int score_blocks(const std::uint8_t* row, int w, const int* ofs, int t, int* scores, unsigned long long& full,
                 unsigned long long& corners) {
    const Bytes tv = splat(t);
    int x = 3;
    for (; x + 16 <= w - 3; x += 16) {
        clear16(scores + x);
        const std::uint8_t* p = row + x;
        const Bytes v = load(p);
        const Bytes hi = add_saturated(v, tv), lo = sub_saturated(v, tv);  // saturation = no such pixel
        Bytes nb[16], nd[16];
        Bytes fail_b = splat(0), fail_d = splat(0);  // lanes where a polarity failed a pair
        auto pair = [&](int k) {
            for (int j : {k, k + 8}) {
                const Bytes q = load(p + ofs[j]);
                nb[j] = at_most(q, hi);
                nd[j] = at_most(lo, q);
            }
            fail_b = either(fail_b, both(nb[k], nb[k + 8]));
            fail_d = either(fail_d, both(nd[k], nd[k + 8]));
        };
        pair(0);
        pair(4);
        if (lane_mask(both(fail_b, fail_d)) == 0xFFFF) continue;
        for (int k : {2, 6, 1, 3, 5, 7}) pair(k);
        const unsigned bright = ~lane_mask(fail_b) & 0xFFFFu;
        const unsigned dark = ~lane_mask(fail_d) & 0xFFFFu;
        if (!(bright | dark)) continue;
        full += lanes(bright | dark);
        unsigned corner = 0;
        if (bright) corner |= ~lane_mask(no_arc(nb)) & bright;
        if (dark) corner |= ~lane_mask(no_arc(nd)) & dark;
        corners += lanes(corner);
        for (; corner; corner &= corner - 1) {
            const int i = __builtin_ctz(corner);
            scores[x + i] = FastDetector::corner_score(p + i, ofs, t);
        }
    }
    return x;
}

}  // namespace
#endif

void FastDetector::score_line(const std::uint8_t* row, int w, int* scores, FastActivity* act) const {
    std::fill(scores, scores + std::min(w, 3), 0);  // [3, x) is cleared by the blocks, [x, w) below
    int ofs[25];
    ring_offsets(w, ofs);
    unsigned long long full = 0, corners = 0;
    const int t = threshold_;
    // Nine contiguous set bits on the 16-pixel circle: AND the mask with itself shifted 1..8,
    // on a doubled copy so arcs may wrap.
    auto nine_in_a_row = [](unsigned m) {
        const unsigned m32 = m | m << 16;
        unsigned r = m32;
        for (int i = 1; i < 9; ++i) r &= m32 >> i;
        return (r & 0xFFFFu) != 0;
    };
    auto classify = [&](int x) {
        const std::uint8_t* p = row + x;
        const int v = p[0];
        unsigned dark = 0, bright = 0;  // bit k: ring pixel k is < v - t / > v + t (strict)
        for (int k = 0; k < 16; ++k) {
            const int q = p[ofs[k]];
            dark |= unsigned(q < v - t) << k;
            bright |= unsigned(q > v + t) << k;
        }
        // Any arc of 9 covers one pixel of every opposite pair (k, k+8): the polarity-wise
        // quick test, counted as the full tests.
        const bool dark_pairs = ((dark | dark >> 8) & 0xFFu) == 0xFFu;
        const bool bright_pairs = ((bright | bright >> 8) & 0xFFu) == 0xFFu;
        if (!dark_pairs && !bright_pairs) return;
        ++full;
        if (!(dark_pairs && nine_in_a_row(dark)) && !(bright_pairs && nine_in_a_row(bright))) return;
        ++corners;
        scores[x] = corner_score(p, ofs, threshold_);
    };
    int x = 3;
#ifdef ORBVP_FAST_BLOCKS
    x = score_blocks(row, w, ofs, t, scores, full, corners);
#endif
    if (x < w) std::fill(scores + x, scores + w, 0);
    for (; x < w - 3; ++x) classify(x);  // the last centres (and every centre without SIMD)
    if (act) {
        act->pixels_tested += (unsigned long long)(w - 6);
        act->full_tests += full;
        act->corners += corners;
    }
}

void FastDetector::nms_row(const int* prev, const int* cur, const int* next, int width, int y, int border,
                           std::vector<Corner>& out) {
    const int x0 = std::max(border, 1), x1 = std::min(width - border, width - 1);
    auto suppress = [&](int x) {
        const int s = cur[x];
        if (!s) return;
        if (s > cur[x - 1] && s > cur[x + 1] && s > prev[x - 1] && s > prev[x] && s > prev[x + 1] && s > next[x - 1] &&
            s > next[x] && s > next[x + 1])
            out.push_back({x, y, s});
    };
    int x = x0;
#ifdef ORBVP_FAST_BLOCKS
    // Few pixels are corners: skip eight scores at a time while they are all 0.
    for (; x + 8 <= x1; x += 8) {
        if (zero8(cur + x)) continue;
        for (int i = x; i < x + 8; ++i) suppress(i);
    }
#endif
    for (; x < x1; ++x) suppress(x);
}

std::vector<Corner> FastDetector::detect(const GrayImage& img, int border, FastActivity* act) const {
    std::vector<Corner> corners;
    const int w = img.width, h = img.height;
    if (w < 7 || h < 7) return corners;
    // Three score lines in a ring, as the hardware keeps them beside LB1.
    std::vector<int> buf(3 * std::size_t(w), 0);
    auto line = [&](int y) { return buf.data() + std::size_t(((y % 3) + 3) % 3) * w; };
    const int y_first = std::max(border, 1), y_last = std::min(h - border, h - 1);
    if (y_first >= y_last) return corners;
    score_row(img, y_first - 1, line(y_first - 1), act);
    score_row(img, y_first, line(y_first), act);
    for (int y = y_first; y < y_last; ++y) {
        score_row(img, y + 1, line(y + 1), act);
        nms_row(line(y - 1), line(y), line(y + 1), w, y, border, corners);
    }
    return corners;
}

}  // namespace orbvp
