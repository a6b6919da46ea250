// One ORB feature as the accelerator writes it to the Output Buffer.
#pragma once
#include <array>
#include <cstdint>

namespace orbvp {

using Descriptor = std::array<std::uint8_t, 32>;  // 256 bits, bit i = bit (i % 8) of byte i / 8

struct Feature {
    int level = 0;
    int x = 0, y = 0;                   // integer pixel in its level
    int score = 0;                      // FAST corner score (OpenCV's cornerScore<16>)
    std::int32_t m10 = 0, m01 = 0;      // intensity moments over the radius-15 disc
    std::int32_t sin_q = 0, cos_q = 1;  // fixed-point sin/cos (orientation.frac_bits fraction bits)
    Descriptor descriptor{};
};

}  // namespace orbvp
