// Descriptor module data path: steered BRIEF. The 512 pattern points are rotated by the
// fixed-point sin/cos from RAM2 and rounded to pixels, then 256 intensity tests are made on the
// smoothed 31x31 patch (RB3).
#pragma once
#include <vector>

#include "modules/common/feature.hpp"
#include "modules/common/gray_image.hpp"
#include "modules/descriptor/brief_pattern.hpp"
#include "modules/orientation/orientation_kernel.hpp"

namespace orbvp {

// Which way the pattern turns (parameter `descriptor.rotation`).
enum class RotationSense {
    // x' = x cos - y sin, y' = x sin + y cos: turns by +theta in image coordinates (y down), as
    // OpenCV does; with theta = atan2(m01, m10) this keeps descriptors rotation invariant.
    Steer,
    // The paper's equation (4) taken literally: x' = x cos + y sin, y' = y cos - x sin (-theta).
    PaperLiteral,
    // RS-BRIEF (rs_brief.hpp): the tests are not turned; the bits are rotated by the angle's bin.
    RsBrief,
};

// What a test's bit means (parameter `descriptor.polarity`).
enum class BitPolarity {
    Paper,   // bit = 1 when I(A) >= I(B), equation (3)
    OpenCv,  // bit = 1 when I(A) <  I(B), the complement
};

struct PixelOffset {
    int dx, dy;
};

// Pattern points after rotation, A0 B0 A1 B1 ... (512 offsets from the feature).
using RotatedPattern = std::vector<PixelOffset>;

// Rotation in Q.F fixed point, rounded half up: (v + 2^(F-1)) >> F.
RotatedPattern rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense);
// The same into a buffer the caller keeps, so the hot path allocates nothing.
void rotate_pattern(const BriefPattern& p, const SinCos& sc, int frac_bits, RotationSense sense, RotatedPattern& out);

// Needs every rotated point inside the image (the border rule guarantees it).
Descriptor describe(const GrayImage& smoothed, int x, int y, const RotatedPattern& points, BitPolarity polarity);
// The same on a window of lines (RB3): `centre` points at the feature, rows `stride` apart.
// `end`, when given, is one past the last byte that may be read: with 3 bytes readable after
// the farthest sampled pixel, AVX2 reads the pixels with 32-bit gathers (same bits).
Descriptor describe(const std::uint8_t* centre, int stride, const RotatedPattern& points, BitPolarity polarity,
                    const std::uint8_t* end = nullptr);

}  // namespace orbvp
