#include "platform/power_model.hpp"

#include <yaml-cpp/yaml.h>

namespace orbvp {

std::vector<BlockActivity> capture_activity(const Soc& soc) {
    std::vector<BlockActivity> out;
    const OrbAccelerator& orb = soc.orb;
    for (const AcceleratorBlock* b : orb.blocks()) out.push_back({b->basename(), b->basename(), b->activity(), b->busy_cycles()});
    out.push_back({"control_unit", "control_unit", ActivityCounters(), orb.cu.busy_cycles()});
    for (const OnChipRam* m : orb.memories()) out.push_back({m->basename(), "ram", m->activity(), 0});
    out.push_back({"axi", "axi", soc.bus.activity(), 0});
    out.push_back({"ddr", "ddr", soc.ddr.activity(), 0});
    return out;
}

std::vector<BlockActivity> activity_diff(const std::vector<BlockActivity>& later,
                                         const std::vector<BlockActivity>& earlier) {
    std::vector<BlockActivity> out = later;
    for (std::size_t i = 0; i < out.size() && i < earlier.size(); ++i) {
        out[i].activity = later[i].activity.diff(earlier[i].activity);
        out[i].busy_cycles = later[i].busy_cycles - earlier[i].busy_cycles;
    }
    return out;
}

PowerModel::PowerModel(const std::string& tech, nlohmann::json resources)
    : events_(EnergyTable::load(tech)), resources_(std::move(resources)) {
    const YAML::Node clocked = YAML::LoadFile(tech)["clocked"];
    if (!clocked || !clocked["alut_pj_per_cycle"] || !clocked["register_pj_per_cycle"])
        throw TechnologyFileError(tech, 0, "clocked", "expected alut_pj_per_cycle and register_pj_per_cycle");
    alut_pj_ = clocked["alut_pj_per_cycle"].as<double>();
    register_pj_ = clocked["register_pj_per_cycle"].as<double>();
    static_w_ = events_.table().block("device").static_mw * 1e-3;
}

double PowerModel::event_pj(const BlockActivity& b) const {
    return b.activity.size() ? events_.energy(b.cost_block, b.activity, sc_core::SC_ZERO_TIME).dynamic_pj : 0.0;
}

double PowerModel::clocked_pj(const BlockActivity& b) const {
    if (!b.busy_cycles) return 0.0;
    const nlohmann::json& r = resources_["blocks"][b.name];
    return double(b.busy_cycles) * (r["aluts"].get<double>() * alut_pj_ + r["registers"].get<double>() * register_pj_);
}

double PowerModel::dynamic_pj(const std::vector<BlockActivity>& blocks) const {
    double pj = 0;
    for (const auto& b : blocks) pj += event_pj(b) + clocked_pj(b);
    return pj;
}

}  // namespace orbvp
