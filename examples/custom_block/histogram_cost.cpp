#include "examples/custom_block/histogram_cost.hpp"

namespace orbvp {

HardwareCost histogram_cost() {
    HardwareCost c;
    c.block = "histogram";
    LogicPart& inc = c.part("increment");
    inc.adder_bits = 32;
    inc.register_bits = 32 + 8;              // the bin read and the pixel that addresses it
    LogicPart& addr = c.part("addressing");  // line and pixel counters, the RAM1 address
    addr.adder_bits = 2 * 16 + 32;
    addr.register_bits = 2 * 16 + 32;
    addr.lut_functions = 8;  // line sequencing
    c.memories.push_back({"bins", 32, 256});
    c.events["pixels"] = {{{"increment", 1}}, {{"bins", 2}}, {}};
    c.events["lines_read"] = {{{"addressing", 1}}, {}, {}};
    return c;
}

}  // namespace orbvp
