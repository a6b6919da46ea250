#include "modules/gaussian/gaussian_cost.hpp"

namespace orbvp {

HardwareCost gaussian_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "gaussian";
    constexpr int kTaps = 7;
    // Per pass: 3 symmetric pre-adds, the 4 distinct taps (18, 34, 48, 56 or 49, 55) as one
    // shift-add each (two for 49 and 55), a 4-input adder tree, the rounding add.
    auto pass = [&](LogicPart& p, int in_bits) {
        const int taps_adders = 4 + (cfg.orb.gaussian_kernel == GaussianCoefficients::Rounded257 ? 2 : 0);
        p.adder_bits =
            3.0 * (in_bits + 1) + taps_adders * (in_bits + 7) + adder_tree_bits(4, in_bits + 7) + (in_bits + 8);
        p.register_bits = 3.0 * (in_bits + 8);
    };
    pass(c.part("vertical"), 8);
    pass(c.part("horizontal"), 16);
    c.part("horizontal").register_bits += kTaps * 16.0;  // the row of vertical sums it slides over
    c.events["pixels"] = {{{"vertical", 1}, {"horizontal", 1}}, {}, {}};
    return c;
}

}  // namespace orbvp
