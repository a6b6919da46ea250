// Feature detection module, moments part: m10 and m01 over the radius-15 disc centred on a
// corner, on the unsmoothed level (OpenCV's umax rows, so angles compare one to one).
#pragma once
#include <array>
#include <cstdint>

#include "modules/common/gray_image.hpp"

namespace orbvp {

constexpr int kPatchRadius = 15;  // 31x31 patch of the paper

// Half-width of each disc row v = 0..15 (OpenCV's symmetrised umax table for patch size 31).
constexpr std::array<int, kPatchRadius + 1> kDiscHalfWidth = {15, 15, 15, 15, 14, 14, 14, 13,
                                                              13, 12, 11, 10, 9,  8,  6,  3};

struct Moments {
    std::int32_t m10 = 0, m01 = 0;
};

// Needs the whole disc inside the image: x, y at least 15 pixels from every edge.
Moments disc_moments(const GrayImage& img, int x, int y);
// The same on a window of lines (RB1): `centre` points at the corner, rows `stride` apart.
Moments disc_moments(const std::uint8_t* centre, int stride);

// Pixels the disc covers (one multiply-accumulate each): the moments unit's activity per feature.
int disc_pixel_count();

}  // namespace orbvp
