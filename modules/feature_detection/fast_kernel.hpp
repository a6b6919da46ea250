// Feature detection module, FAST part: FAST-9 on the 16-pixel Bresenham circle of radius 3, with
// OpenCV's corner score and 3x3 non-maximum suppression (strictly greater than all 8 neighbours),
// computed line by line as the hardware does from the 31x31 window of LB1/RB1.
#pragma once
#include <array>
#include <vector>

#include "modules/common/gray_image.hpp"

namespace orbvp {

struct Corner {
    int x, y, score;
};

struct FastActivity {
    unsigned long long pixels_tested = 0;  // centre pixels that entered the segment test
    unsigned long long full_tests = 0;     // pixels that passed the opposite-pair quick reject
    unsigned long long corners = 0;        // pixels that passed the segment test (before NMS)
};

class FastDetector {
public:
    explicit FastDetector(int threshold);

    int threshold() const { return threshold_; }
    // Corner score of every pixel of line y (0 where not a corner, and outside [3, w-4] x [3, h-4]).
    void score_row(const GrayImage& img, int y, int* scores, FastActivity* activity = nullptr) const;
    // The same on a window of lines (LB1): `line` is the row scored, rows `width` apart, the
    // three above and below present.
    void score_line(const std::uint8_t* line, int width, int* scores, FastActivity* activity = nullptr) const;
    // The corners of line y that survive 3x3 NMS and lie at least `border` pixels inside the level.
    static void nms_row(const int* prev, const int* cur, const int* next, int width, int y, int border,
                        std::vector<Corner>& out);
    // Whole-level detection in raster order (what the streaming hardware emits).
    std::vector<Corner> detect(const GrayImage& img, int border, FastActivity* activity = nullptr) const;

    // Score of one pixel known to be a corner: the largest threshold at which it still is one.
    static int corner_score(const std::uint8_t* p, const int* offsets, int threshold);

private:
    int threshold_;
};

}  // namespace orbvp
