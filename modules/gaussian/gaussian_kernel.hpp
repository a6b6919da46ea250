// Gaussian filter data path: 7x7, sigma 2 (OpenCV ORB's smoothing), separable with integer Q8
// taps: a horizontal pass over each line (LB2 -> RB2) and a vertical pass over 7 of them; the
// result is (sum + 2^15) >> 16, saturated. Borders reflect without repeating the edge
// (OpenCV's BORDER_REFLECT_101), so the whole level is smoothed, as OpenCV's ORB smooths it.
#pragma once
#include <array>
#include <cstdint>

#include "modules/common/gray_image.hpp"

namespace orbvp {

enum class GaussianCoefficients {
    // OpenCV's bit-exact kernel (error-diffused rounding, sums to 256): what cv::GaussianBlur
    // computes on a standalone 8-bit image. A hardware-natural choice: unity gain.
    Exact256,
    // Per-tap rounding of the float kernel (sums to 257), what OpenCV's fixed-point sepFilter2D
    // would use. Brightens by 257^2/2^16 (+0.8 %). (Debian's OpenCV 4.6 ORB blurs in float
    // instead: exact256 is within 1 grey level of it on ~1.5 % of pixels; tests/model measure it.)
    Rounded257,
};

constexpr int kGaussianTaps = 7;
constexpr int kGaussianRadius = 3;

class GaussianFilter {
public:
    explicit GaussianFilter(GaussianCoefficients c);
    const std::array<std::uint16_t, kGaussianTaps>& taps() const { return taps_; }

    // Horizontal pass of source line y (Q8 sums, one per pixel).
    void horizontal(const GrayImage& src, int y, std::uint16_t* out) const { horizontal(src.row(y), src.width, out); }
    void horizontal(const std::uint8_t* line, int width, std::uint16_t* out) const;
    // Vertical pass over seven horizontal lines (line y-3 .. y+3, already reflected).
    void vertical(const std::uint16_t* const lines[kGaussianTaps], int width, std::uint8_t* out) const;
    // Source line feeding tap j (0..6) of output line y, reflected at the borders.
    static int source_line(int y, int j, int height);

    GrayImage smooth(const GrayImage& src) const;

private:
    std::array<std::uint16_t, kGaussianTaps> taps_;
};

}  // namespace orbvp
