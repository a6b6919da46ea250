// Resize module data path: bilinear down-scaling in fixed point, one output line at a time, as the
// hardware streams it (two source lines in, one level line out).
#pragma once
#include <cstdint>
#include <vector>

#include "modules/common/gray_image.hpp"

namespace orbvp {

// How source coordinates and weights are formed (parameter `pyramid.rule`).
enum class ResizeRule {
    // OpenCV's INTER_LINEAR_EXACT: half-pixel centres, scale = src/dst per axis (640/533 is not 1.2),
    // Q8 weights rounded to nearest, Q16 products rounded: bit-identical to cv::resize.
    LinearExact,
    // A cheaper hardware rule: one Q16 step of exactly `pyramid.scale` on both axes, accumulated,
    // weights truncated to Q8. Drifts up to ~0.4 px at the right edge of 533-wide levels.
    HardwareStep,
};

struct ResizeTap {
    int index0, index1;  // source samples (clamped to the image)
    int weight1;         // Q8 weight of index1; index0 gets 256 - weight1
};

class BilinearResizer {
public:
    BilinearResizer(int src_w, int src_h, int dst_w, int dst_h, ResizeRule rule, double nominal_scale);

    int dst_width() const { return int(x_taps_.size()); }
    int dst_height() const { return int(y_taps_.size()); }
    const ResizeTap& row_tap(int dy) const { return y_taps_[dy]; }
    // One output line from the two source lines named by row_tap(dy).
    void output_row(int dy, const std::uint8_t* src_row0, const std::uint8_t* src_row1, std::uint8_t* out) const;
    GrayImage resize(const GrayImage& src) const;

    // Source lines the hardware must have read before it can emit line dy (line-buffer depth).
    int source_lines_needed(int dy) const { return y_taps_[dy].index1 + 1; }

private:
    std::vector<ResizeTap> x_taps_, y_taps_;
    int src_width_;
    // The vertical pass over a source line, Q8, and one sample beyond it (0): the AVX2 pass
    // reads samples index0 and index0 + 1 with one 32-bit load.
    mutable std::vector<std::uint16_t> vertical_;
    // The horizontal taps as arrays for that pass, which needs every tap's index1 to be index0 + 1
    // or weightless (true of both rules: only a clamped tap has index1 == index0, with weight 0).
    std::vector<std::int32_t> x_index0_, x_weight0_, x_weight1_;
    bool adjacent_taps_ = true;
};

// Level sizes exactly as OpenCV's ORB rounds them: cvRound(size0 / scale^k) with float scale.
struct LevelSize {
    int width, height;
};
std::vector<LevelSize> pyramid_sizes(int width, int height, int levels, double scale);

}  // namespace orbvp
