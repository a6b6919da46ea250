#include "modules/feature_detection/fast_kernel.hpp"

#include <algorithm>
#ifdef __SSE2__
#include <emmintrin.h>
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
    int d[25];
    const int v = p[0];
    for (int k = 0; k < 25; ++k) d[k] = v - p[ofs[k]];
    // Arcs k..k+8 and k+1..k+9 share the eight pixels k+1..k+8: one pass per even k.
    int best = threshold + 1;
    for (int k = 0; k < 16; k += 2) {
        int lo = d[k + 1], hi = d[k + 1];
        for (int j = 2; j < 9; ++j) {
            lo = std::min(lo, d[k + j]);
            hi = std::max(hi, d[k + j]);
        }
        best = std::max({best, std::min(lo, d[k]), std::min(lo, d[k + 9]), -std::max(hi, d[k]), -std::max(hi, d[k + 9])});
    }
    return best - 1;
}

void FastDetector::score_row(const GrayImage& img, int y, int* scores, FastActivity* act) const {
    if (y < 3 || y >= img.height - 3) {
        std::fill(scores, scores + img.width, 0);
        return;
    }
    score_line(img.row(y), img.width, scores, act);
}

void FastDetector::score_line(const std::uint8_t* row, int w, int* scores, FastActivity* act) const {
    std::fill(scores, scores + w, 0);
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
#ifdef __SSE2__
    // 16 centres at a time: a pixel can only pass the opposite-pair test above if, for each of
    // the pairs 0/8, 2/10, 4/12 and 6/14, one pixel differs from it by more than t (of either
    // polarity: a necessary condition of the polarity-wise test). Only those go to classify(),
    // so corners, scores and the activity counters are exactly those of the scalar loop.
    const __m128i tv = _mm_set1_epi8(char(threshold_)), zero = _mm_setzero_si128();
    for (; x + 16 <= w - 3; x += 16) {
        const std::uint8_t* p = row + x;
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        const __m128i hi = _mm_adds_epu8(v, tv), lo = _mm_subs_epu8(v, tv);
        auto differs = [&](int o) {  // non-zero where ring pixel > v + t or < v - t
            const __m128i q = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + o));
            return _mm_or_si128(_mm_subs_epu8(q, hi), _mm_subs_epu8(lo, q));
        };
        const __m128i a = _mm_or_si128(differs(ofs[0]), differs(ofs[8]));
        const __m128i b = _mm_or_si128(differs(ofs[4]), differs(ofs[12]));
        const __m128i c = _mm_or_si128(differs(ofs[2]), differs(ofs[10]));
        const __m128i d = _mm_or_si128(differs(ofs[6]), differs(ofs[14]));
        const __m128i any_zero = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(a, zero), _mm_cmpeq_epi8(b, zero)),
                                              _mm_or_si128(_mm_cmpeq_epi8(c, zero), _mm_cmpeq_epi8(d, zero)));
        unsigned mask = ~unsigned(_mm_movemask_epi8(any_zero)) & 0xFFFFu;
        while (mask) {
            classify(x + __builtin_ctz(mask));
            mask &= mask - 1;
        }
    }
#endif
    for (; x < w - 3; ++x) classify(x);
    if (act) {
        act->pixels_tested += (unsigned long long)(w - 6);
        act->full_tests += full;
        act->corners += corners;
    }
}

void FastDetector::nms_row(const int* prev, const int* cur, const int* next, int width, int y, int border,
                           std::vector<Corner>& out) {
    const int x0 = std::max(border, 1), x1 = std::min(width - border, width - 1);
    for (int x = x0; x < x1; ++x) {
        const int s = cur[x];
        if (!s) continue;
        if (s > cur[x - 1] && s > cur[x + 1] && s > prev[x - 1] && s > prev[x] && s > prev[x + 1] &&
            s > next[x - 1] && s > next[x] && s > next[x + 1])
            out.push_back({x, y, s});
    }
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
