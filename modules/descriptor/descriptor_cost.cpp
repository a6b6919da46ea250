#include "modules/descriptor/descriptor_cost.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "modules/descriptor/brief_pattern.hpp"
#include "modules/descriptor/rs_brief.hpp"

namespace orbvp {
namespace {
constexpr std::size_t kWindowTerm = 3;  // the basis term of the read ports (below)

// RS-BRIEF's engines from their parts (no Yosys run of them): a lane tests fixed pixels, so its
// two read ports select among the 256/T pixels its pairs name (wires when T = 256), not the
// whole window, and nothing is turned; the angle's bin and the bit rotation follow the tests.
void rs_brief_parts(HardwareCost& c, const AccelConfig& cfg) {
    const int engines = cfg.descriptor.engines, t = cfg.descriptor.tests_per_cycle, p = engines * t;
    const int per_lane = (kDescriptorBits + t - 1) / t;
    LogicPart& lanes = c.part("engines");
    lanes.adder_bits = double(p) * 8;  // the comparison of two 8-bit pixels
    if (per_lane > 1) {
        lanes.mux_bits = double(p) * 2 * 8;
        lanes.mux_inputs = per_lane;
    }
    LogicPart& bin = c.part("angle_bin");  // |sin|, |cos|, the octant swap, four compares against tan
    const int w = cfg.orb.orientation.frac_bits + 2;
    bin.adder_bits = 2.0 * w + 6;  // the two magnitudes, the bin's add or subtract
    // |cos| tan as shift-adds (one adder a set bit after the first), then the compare.
    for (const std::int64_t tq : kRsBriefTanQ16)
        bin.adder_bits += __builtin_popcountll(std::uint64_t(tq)) * double(w + 17);
    bin.mux_bits = 2.0 * w;
    bin.register_bits = 5;
    LogicPart& rot = c.part("bit_rotator");  // 8 groups of 32 bits, five 2:1 stages each, per engine
    rot.mux_bits = double(engines) * kDescriptorBits * 5;
    LogicPart& reg = c.part("descriptor_register");
    reg.register_bits = double(kDescriptorBits) * engines;
    reg.lut_functions = 24;
    c.events["features"] = {{{"descriptor_register", 1}, {"angle_bin", 1}, {"bit_rotator", 1}}, {}, {}};
    c.events["bit_tests"] = {{{"engines", 1.0 / p}}, {}, {}};
    c.events["point_rotations"] = {{}, {}, {}};  // none: the tests are never turned
}
}  // namespace

const SynthFit& descriptor_synth_fit() {
    // The engine's RTL (modules/descriptor/rtl: T identical lanes and what they share) as Yosys
    // synthesized it (synth_results.csv, columns T, F, H). The form follows the lanes: a fixed
    // shared part, then per lane a constant (the comparison), a part growing with the fraction
    // bits (the products in logic, the sums and the rounding are F + 2 bits wide) and the two
    // read ports, each a (2H+1)^2-byte-to-byte multiplexer.
    static const std::vector<SynthResult> rows = {
#include "modules/descriptor/rtl/synth_results.inc"
    };
    static const SynthFit fit(rows, [](const std::array<int, 3>& p) {
        const double t = p[0], f = p[1], w = 2.0 * p[2] + 1;
        return std::vector<double>{1, t, t * f, t * w * w};
    });
    return fit;
}

HardwareCost descriptor_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "descriptor";
    if (cfg.descriptor.decoupled()) {
        // The feature queue: a RAM3 index per slot, read and write pointers and the full compare
        // (the patches are in the patch buffer, a memory of the accelerator's own).
        const int depth = cfg.descriptor.queue_depth;
        const int index_bits = int(std::ceil(std::log2(double(cfg.orb.features_max_per_level) + 1)));
        const int pointer_bits = std::max(1, int(std::ceil(std::log2(double(depth)))));
        LogicPart& q = c.part("feature_queue");
        q.register_bits = double(depth) * index_bits + 2.0 * (pointer_bits + 1);
        q.adder_bits = 3.0 * (pointer_bits + 1);
        q.lut_functions = 6;
        c.events["patch_bytes"] = {
            {{"feature_queue", 1.0 / (double(2 * cfg.lb3_half + 1) * (2 * cfg.lb3_half + 1))}}, {}, {}};
    }
    const int side = 2 * cfg.lb3_half + 1, engines = cfg.descriptor.engines;
    const int t = cfg.descriptor.tests_per_cycle, p = engines * t;
    const int coord_bits = 6;
    if (cfg.descriptor.whole_image()) {
        // RB3 of its own, loaded from the whole-image RAM a patch line at a time (synchronized:
        // RB3 belongs to the LB3 module).
        c.part("rb3").register_bits = double(side) * side * 8;
        c.events["patch_bytes"] = {{{"rb3", 1.0 / (double(side) * side)}}, {}, {}};
    }
    if (cfg.orb.descriptor_rotation == RotationSense::RsBrief) {
        rs_brief_parts(c, cfg);
        return c;
    }
    // The engines: each its rotation, two RB3 read ports and comparison per test, from Yosys.
    const SynthFit& fit = descriptor_synth_fit();
    const SynthResult engine = fit.at({t, cfg.orb.orientation.frac_bits, cfg.lb3_half});
    LogicPart& lanes = c.part("engines");
    lanes.lut_functions = engines * engine.aluts;
    lanes.register_bits = engines * engine.registers;
    lanes.source =
        "Yosys (hierarchical, products in logic): modules/descriptor/rtl/synth_results.csv, "
        "least squares in 1, T, T F, T (2H+1)^2";
    // RB3 read ports beyond the two per test the lanes have (descriptor.rb3_read_ports): idle
    // multiplexers, each half of a lane's window term.
    const int spare = cfg.descriptor.read_ports() - 2 * p;
    if (spare > 0) {
        LogicPart& ports = c.part("spare_read_ports");
        ports.lut_functions = spare * fit.coefficient(0, kWindowTerm) * side * side / 2;
        ports.register_bits = spare * fit.coefficient(1, kWindowTerm) * side * side / 2;
        ports.source = "Yosys: half the window term of a lane (modules/descriptor/rtl/synth_results.csv)";
    }
    // The engine hands out T bits a clock: the descriptor register collects them, the pair
    // counter and the hold/release handshake with the Control Unit run the engine (not in the RTL).
    LogicPart& reg = c.part("descriptor_register");
    reg.register_bits = double(kDescriptorBits) * engines;
    reg.lut_functions = 24;
    // The 256 pairs, p per cycle: 4 coordinates of coord_bits each.
    c.memories.push_back({"pattern", 4 * coord_bits * p, std::uint64_t((kDescriptorBits + p - 1) / p)});
    c.events["features"] = {{{"descriptor_register", 1}}, {}, {}};
    c.events["bit_tests"] = {{{"engines", 1.0 / p}}, {{"pattern", 1.0 / p}}, {}};  // a test is a lane
    c.events["point_rotations"] = {{}, {}, {}};  // inside the lanes (counted under bit_tests)
    return c;
}

}  // namespace orbvp
