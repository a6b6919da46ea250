#include "modules/resize/resize_cost.hpp"

namespace orbvp {

HardwareCost resize_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "resize";
    constexpr int kWeightBits = 11;            // INTER_LINEAR_EXACT's Q11 weights (the wider of the two rules)
    LogicPart& coord = c.part("coordinates");  // x and y source positions in Q16
    coord.adder_bits = 2 * 32;
    coord.register_bits = 2 * 32;
    coord.lut_functions = 16;  // line/pixel sequencing
    LogicPart& interp = c.part("interpolation");
    interp.multipliers = {{8, kWeightBits}, {8, kWeightBits}, {8 + kWeightBits, kWeightBits}};
    interp.adder_bits = 3 * (8 + 2 * kWeightBits) + 8;  // the lerp sums and the final rounding
    interp.register_bits = 3 * (8 + 2 * kWeightBits) + 8;
    // Two source lines side by side (16 bits wide), one word per pixel column.
    c.memories.push_back({"line_registers", 16, std::uint64_t(cfg.frame_max_width)});
    c.events["pixels_out"] = {{{"interpolation", 1}, {"coordinates", 0.5}}, {{"line_registers", 1}}, {}};
    // A source line written into the line store; the counter counts lines, so the cost is that
    // of a level-0 line (an upper bound for the smaller levels).
    c.events["lines_read"] = {{{"coordinates", 0.5}}, {{"line_registers", double(cfg.frame_max_width)}}, {}};
    return c;
}

}  // namespace orbvp
