#include "tlm/cost_model.hpp"

#include <cmath>
#include <stdexcept>

namespace orbvp {

Resources& Resources::operator+=(const Resources& o) {
    aluts += o.aluts;
    registers += o.registers;
    dsps += o.dsps;
    m20k_blocks += o.m20k_blocks;
    bram_bytes += o.bram_bytes;
    m20k_bytes += o.m20k_bytes;
    return *this;
}

nlohmann::json Resources::to_json() const {
    return {{"aluts", std::llround(aluts)},
            {"registers", std::llround(registers)},
            {"dsps", std::llround(dsps)},
            {"m20k_blocks", std::llround(m20k_blocks)},
            {"bram_bytes", std::llround(bram_bytes)},
            {"m20k_bytes", std::llround(m20k_bytes)}};
}

Resources CostModel::resources(const LogicPart& p) const {
    Resources r;
    // An N:1 multiplexer is a tree of k:1 LUT multiplexers: ceil((N-1)/(k-1)) LUTs per bit.
    const double k = t_("logic.mux_inputs_per_alut");
    const double mux_luts = p.mux_inputs > 1 ? std::ceil((p.mux_inputs - 1) / (k - 1)) : 0;
    r.aluts = p.adder_bits * t_("logic.aluts_per_adder_bit") + p.mux_bits * mux_luts + p.lut_functions;
    r.registers = p.register_bits;
    const double w = t_("dsp.max_width");
    for (const auto& [a, b] : p.multipliers) r.dsps += std::ceil(a / w) * std::ceil(b / w);
    return r;
}

M20kMapping CostModel::m20k(const MemoryPart& m) const {
    // The fewest blocks over the width/depth modes, as the EPE and Quartus map a logical RAM.
    M20kMapping best;
    const auto& widths = t_.list("m20k.widths");
    const auto& depths = t_.list("m20k.depths");
    for (std::size_t i = 0; i < widths.size(); ++i) {
        const int w = int(widths[i]);  // whole and positive: Technology checked them
        const std::uint64_t depth = std::uint64_t(depths[i]);
        const int across = int((m.width_bits + w - 1) / w);
        const int down = int((m.depth + depth - 1) / depth);
        if (best.blocks == 0 || across * down < best.blocks) best = {w, int(depth), across * down, across};
    }
    return best;
}

Resources CostModel::resources(const MemoryPart& m) const {
    Resources r;
    const M20kMapping map = m20k(m);
    r.m20k_blocks = map.blocks;
    r.m20k_bytes = map.blocks * t_("m20k.bits") / 8;
    r.bram_bytes = double(m.width_bits) * double(m.depth) / 8;
    return r;
}

Resources CostModel::resources(const HardwareCost& c) const {
    Resources r;
    for (const auto& p : c.logic) r += resources(p);
    for (const auto& m : c.memories) r += resources(m);
    return r;
}

double CostModel::event_pj(const HardwareCost& c, const std::string& event) const {
    const auto it = c.events.find(event);
    if (it == c.events.end())
        throw std::runtime_error("cost model: block '" + c.block + "' counts event '" + event +
                                 "' but its cost declaration gives it no use (modules/<block>/*_cost.cpp)");
    const double toggle = t_("logic.toggle_rate");
    double pj = 0;
    for (const auto& [name, times] : it->second.parts) {
        const LogicPart* p = c.find_part(name);
        if (!p)
            throw std::logic_error("cost model: block '" + c.block + "' event '" + event + "' uses unknown part '" +
                                   name + "'");
        const Resources r = resources(*p);
        pj += times * (toggle * (r.aluts * t_("logic.alut_toggle_pj") + r.registers * t_("logic.register_toggle_pj")) +
                       r.dsps * t_("dsp.multiply_pj"));
    }
    for (const auto& [name, accesses] : it->second.memories) {
        const MemoryPart* m = c.find_memory(name);
        if (!m)
            throw std::logic_error("cost model: block '" + c.block + "' event '" + event + "' uses unknown memory '" +
                                   name + "'");
        pj += accesses * (m20k(*m).per_access * t_("m20k.access_pj") + m->width_bits * t_("m20k.bit_pj"));
    }
    for (const auto& [key, times] : it->second.technology_pj) pj += times * t_(key);
    return pj;
}

double CostModel::clocked_pj_per_cycle(const HardwareCost& c) const {
    const Resources r = resources(c);
    return r.registers * t_("clock.register_pj") + r.m20k_blocks * t_("clock.m20k_pj") + r.dsps * t_("clock.dsp_pj");
}

double CostModel::static_share_w(const Resources& r) const {
    auto area = [&](double aluts, double m20k, double dsps) {
        return aluts + m20k * t_("area.m20k_in_aluts") + dsps * t_("area.dsp_in_aluts");
    };
    return t_("device.static_w") * area(r.aluts, r.m20k_blocks, r.dsps) /
           area(t_("device.aluts"), t_("device.m20k_blocks"), t_("device.dsps"));
}

}  // namespace orbvp
