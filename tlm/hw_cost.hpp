// What a block is made of and what each of its activity events switches: the input of the
// resource and energy models. Blocks declare it (modules/<block>/<block>_cost.*) from their
// parameters; the technology file turns it into ALUTs, registers, DSP and M20K blocks, energy
// per event and clocked energy per cycle (tlm/cost_model.*). An event a block counts without
// declaring its use here is an error, never a silent zero.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace orbvp {

// One kind of logic in a block, in primitives whose cost the technology file gives.
struct LogicPart {
    std::string name;
    double adder_bits = 0;  // adders, subtractors, comparators: one carry-chain ALUT per bit
    double mux_bits = 0;    // output bits of multiplexers of `mux_inputs` inputs
    int mux_inputs = 2;
    double lut_functions = 0;  // random logic of up to six inputs (decoders, AND trees, FSMs): one ALUT each
    double register_bits = 0;
    std::vector<std::pair<int, int>> multipliers;  // a x b bit products in DSP blocks
    std::string source;  // where ALUTs and registers given as lut_functions/register_bits come from (report)
};

// A logical RAM (width x depth bits) mapped onto M20K blocks in their best width/depth mode.
struct MemoryPart {
    std::string name;
    int width_bits = 8;
    std::uint64_t depth = 0;
};

// What one occurrence of an event switches: logic parts (each part's ALUTs and registers
// toggle, its multipliers multiply), memory accesses (a full-width access of the part), and
// technology energies by key (DDR and I/O per byte).
struct EventUse {
    std::vector<std::pair<std::string, double>> parts;          // {logic part, times}
    std::vector<std::pair<std::string, double>> memories;       // {memory part, accesses}
    std::vector<std::pair<std::string, double>> technology_pj;  // {technology key, times}
};

struct HardwareCost {
    std::string block;
    std::vector<LogicPart> logic;
    std::vector<MemoryPart> memories;
    std::map<std::string, EventUse> events;

    LogicPart& part(const std::string& name);  // adds one if absent
    const LogicPart* find_part(const std::string& name) const;
    const MemoryPart* find_memory(const std::string& name) const;
};

// Adder bits of a balanced tree summing n inputs of w bits (each level one bit wider).
inline double adder_tree_bits(int n, int w) {
    double bits = 0;
    while (n > 1) {
        bits += double(n / 2) * (w + 1);
        n = (n + 1) / 2;
        ++w;
    }
    return bits;
}

}  // namespace orbvp
