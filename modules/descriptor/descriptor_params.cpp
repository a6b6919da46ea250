#include "modules/descriptor/descriptor_params.hpp"

#include <string>

namespace orbvp {

const ParamTable<DescriptorParams>& DescriptorParams::params() {
    static const auto table =
        ParamTable<DescriptorParams>()
            .integer("descriptor.tests_per_cycle", &DescriptorParams::tests_per_cycle, 8, 1, 256, "tests",
                     "BRIEF intensity tests per cycle of one descriptor engine (paper silent; 8, each reading 2 of "
                     "RB3's "
                     "read ports)")
            .range(1, 16, "assumption: 1 (a serial unit) to 16 (32 of RB3's read ports)")
            .integer("descriptor.latency_cycles", &DescriptorParams::latency_cycles, 2, 0, 1024, "cycles",
                     "clocks a feature takes beyond one per group of tests: the 3 register stages of "
                     "modules/descriptor/rtl/descriptor_engine.v (products, rounded offsets, RB3 reads + compares) "
                     "less the one the last group enters by, which test_descriptor_rtl measures")
            .integer("descriptor.engines", &DescriptorParams::engines, 1, 1, 64, "",
                     "descriptor units working in parallel on the features of one held row (paper: one)")
            .integer("descriptor.rb3_read_ports", &DescriptorParams::rb3_read_ports, 0, 0, 1024, "",
                     "byte read ports of RB3 (each a window-to-byte multiplexer), shared by the engines, 2 per test: "
                     "2 x engines x tests_per_cycle must fit; 0 = as many as they need")
            .choice("descriptor.buffering", &DescriptorParams::buffering,
                    {{"synchronized", DescriptorBuffering::Synchronized},
                     {"whole_image", DescriptorBuffering::WholeImage},
                     {"decoupled", DescriptorBuffering::Decoupled}},
                    "smoothed-image buffering (paper, section III.B): synchronized = LB3 shifts with LB2 and both hold "
                    "while the descriptor works; whole_image = the straightforward design: the whole smoothed level "
                    "in an on-chip RAM, descriptors after it; decoupled = each feature and its patch (captured from "
                    "LB3) wait in a queue of descriptor.queue_depth for the engines, the stream held only when the "
                    "queue is full")
            .integer("descriptor.image_ram_bytes", &DescriptorParams::image_ram_bytes, 0, 0, 1LL << 30, "bytes",
                     "bytes of the whole_image RAM; 0 = frame.max_width x frame.max_height (the largest level)")
            .integer("descriptor.queue_depth", &DescriptorParams::queue_depth, 8, 1, 256, "features",
                     "features (each with its patch in the patch buffer) the decoupled descriptor's queue holds "
                     "(assumption: 8, a few rows' worth of a textured scene's features at one engine)")
            .range(8, 8, "not sampled: the depth is a design choice, not a tolerance")
            .choice("descriptor.impl", &DescriptorParams::impl, {{"model", BlockImpl::Model}, {"rtl", BlockImpl::Rtl}},
                    "descriptor engine: model = the C++ kernel; rtl = its Verilog (modules/descriptor/rtl) Verilated "
                    "and clocked descriptor.tests_per_cycle tests a cycle, bit-identical and slower");
    return table;
}

void DescriptorParams::resolve(const ParamSet& p, int max_width, int max_height) {
    if (rb3_read_ports && 2 * engines * tests_per_cycle > rb3_read_ports) {
        const std::string& key = key_of(&DescriptorParams::engines);
        throw ParamError(p.spec(key).origin + ": " + key + " = " + std::to_string(engines) + ": " +
                         std::to_string(engines) + " engines x " + std::to_string(tests_per_cycle) +
                         " tests per cycle need 2 read ports per test, more than RB3's " +
                         std::to_string(rb3_read_ports) + " read ports (descriptor.rb3_read_ports)");
    }
    const std::uint64_t largest = std::uint64_t(max_width) * std::uint64_t(max_height);
    if (!image_ram_bytes) image_ram_bytes = largest;
    if (whole_image() && image_ram_bytes < largest)
        throw p.invalid(key_of(&DescriptorParams::image_ram_bytes), "at least " + std::to_string(largest) +
                                                                        " bytes with descriptor.buffering = "
                                                                        "whole_image: the "
                                                                        "largest level (frame.max_width x "
                                                                        "frame.max_height) must fit in the RAM");
}

}  // namespace orbvp
