// An 8-bit grayscale image as the accelerator sees it: a dense raster, row-major.
// Plain data, no OpenCV, so every kernel can be tested alone and reused by the SystemC modules.
#pragma once
#include <cstdint>
#include <vector>

namespace orbvp {

struct GrayImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height, row-major, no padding

    GrayImage() = default;
    GrayImage(int w, int h, std::uint8_t fill = 0)
        : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}

    std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
    std::uint8_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    const std::uint8_t* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * width; }
    std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width; }
    bool empty() const { return pixels.empty(); }
};

}  // namespace orbvp
