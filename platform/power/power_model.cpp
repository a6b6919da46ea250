#include "platform/power/power_model.hpp"

#include "platform/host/bundled_data.hpp"
#include "tlm/config/param_set.hpp"
#include "tlm/memory_costs.hpp"

namespace orbvp {

std::vector<BlockActivity> capture_activity(const Soc& soc) {
    std::vector<BlockActivity> out;
    const OrbAccelerator& orb = soc.orb;
    for (const AcceleratorBlock* b : orb.blocks()) out.push_back({b->basename(), b->activity(), b->busy_cycles()});
    out.push_back({"control_unit", ActivityCounters(), orb.control_unit.busy_cycles()});
    for (const LineBufferModule* lb : orb.line_buffers()) out.push_back({lb->basename(), lb->activity(), 0});
    for (const OnChipRam* m : orb.memories()) out.push_back({m->basename(), m->activity(), 0});
    out.push_back({"axi", soc.bus.activity(), 0});
    out.push_back({"l2", soc.l2.activity(), 0});
    out.push_back({"ddr", soc.ddr.activity(), 0});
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

std::string technology_path(const std::string& power_technology) {
    return power_technology.empty() ? data_paths::default_technology_file() : power_technology;
}

std::string technology_path(const SocConfig& c) { return technology_path(c.power_technology); }

Technology load_technology(const SocConfig& c) {
    const std::string path = technology_path(c);
    Technology t = [&] {
        try {
            return Technology::load(path);
        } catch (const TechnologyFileError& e) {
            // Where the file was named too (the scenario's line), unless it is the bundled one.
            const std::string at = c.technology_origin == "default" ? "" : c.technology_origin + ": ";
            throw ParamError(at + "power.technology: " + e.what());
        }
    }();
    if (c.accel.clock_hz > t("device.max_clock_hz"))
        throw ParamError("clock.hz = " + std::to_string(c.accel.clock_hz) + ": above the device's maximum clock " +
                         std::to_string(t("device.max_clock_hz")) + " Hz (" + path + ": device.max_clock_hz)");
    return t;
}

nlohmann::json EnergyBreakdown::to_json_mj() const {
    return {{"events", events * 1e3},
            {"clocked", clocked * 1e3},
            {"device_static", device_static * 1e3},
            {"ddr_background", ddr_background * 1e3},
            {"cpu", cpu * 1e3},
            {"total", total() * 1e3}};
}

PowerModel::PowerModel(const SocConfig& cfg, const Soc& soc, const Technology& tech)
    : t_(tech),
      model_(tech),
      costs_(soc.orb.costs(cfg.accel)),
      clock_hz_(cfg.accel.clock_hz),
      gated_(cfg.clock_gating_idle()),
      accelerator_(!cfg.software_orb()) {
    accelerator_count_ = costs_.size();
    costs_.push_back(axi_cost(unsigned(cfg.accel.bus_width_bytes), soc.bus.initiator_count()));
    costs_.push_back(l2_cost(cfg.l2.line_bytes));
    costs_.push_back(ddr_cost());
    const std::string core = "cpu." + cfg.sw.cpu_core + ".";
    // Dynamic power scales with the clock at a fixed voltage (an assumption: no DVFS table).
    const double idle = t_(core + "idle_w"), active = t_(core + "active_w");
    cpu_idle_w_ = idle;
    cpu_active_w_ = idle + (active - idle) * cfg.sw.cpu_clock_hz / t_(core + "nominal_hz");
}

const HardwareCost& PowerModel::cost(const std::string& block) const {
    for (const auto& c : costs_)
        if (c.block == block) return c;
    throw std::logic_error("power model: block '" + block + "' declares no cost (add it to OrbAccelerator::costs)");
}

double PowerModel::event_pj(const BlockActivity& b) const {
    double pj = 0;
    if (!b.activity.size()) return pj;  // the Control Unit counts no events
    std::vector<EventEnergy>& known = event_energy_[b.name];
    const auto& entries = b.activity.entries();
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (i == known.size() || known[i].event != entries[i].event) {  // a new event, or another order
            known.resize(i);
            known.push_back({entries[i].event, model_.event_pj(cost(b.name), entries[i].event)});
        }
        pj += double(entries[i].count) * known[i].pj;
    }
    return pj;
}

double PowerModel::event_pj(const std::vector<BlockActivity>& blocks) const {
    double pj = 0;
    for (const auto& b : blocks) pj += event_pj(b);
    return pj;
}

double PowerModel::clocked_w(const std::string& block) const {
    if (!accelerator_) return 0;
    for (std::size_t i = 0; i < accelerator_count_; ++i)
        if (costs_[i].block == block) return model_.clocked_pj_per_cycle(costs_[i]) * 1e-12 * clock_hz_;
    return 0;
}

double PowerModel::clocked_w() const {
    double w = 0;
    if (!accelerator_) return w;
    for (std::size_t i = 0; i < accelerator_count_; ++i)
        w += model_.clocked_pj_per_cycle(costs_[i]) * 1e-12 * clock_hz_;
    return w;
}

double PowerModel::static_share_w(const std::string& block) const {
    return model_.static_share_w(model_.resources(cost(block)));
}

EnergyBreakdown PowerModel::frame_energy(const std::vector<BlockActivity>& activity, double busy_s, double cpu_s,
                                         double period_s) const {
    return frame_energy(event_pj(activity), busy_s, cpu_s, period_s);
}

EnergyBreakdown PowerModel::frame_energy(double events_pj, double busy_s, double cpu_s, double period_s) const {
    EnergyBreakdown e;
    if (!accelerator_) {  // ORB in software: a processor system without the FPGA
        e.cpu = cpu_active_w_ * cpu_s + cpu_idle_w_ * std::max(0.0, period_s - cpu_s);
        return e;
    }
    e.events = events_pj * 1e-12;
    e.clocked = clocked_w() * (gated_ ? busy_s : period_s);
    e.device_static = static_w() * period_s;
    e.ddr_background = ddr_background_w() * period_s;
    e.cpu = cpu_active_w_ * cpu_s + cpu_idle_w_ * std::max(0.0, period_s - cpu_s);
    return e;
}

nlohmann::json PowerModel::resources_json() const {
    nlohmann::json blocks = nlohmann::json::object();
    Resources total;
    for (std::size_t i = 0; i < accelerator_count_; ++i) {
        const HardwareCost& c = costs_[i];
        const Resources r = model_.resources(c);
        total += r;
        nlohmann::json j = r.to_json();
        for (const auto& p : c.logic) {
            j["parts"][p.name] = model_.resources(p).to_json();
            if (!p.source.empty()) j["parts"][p.name]["source"] = p.source;
        }
        for (const auto& m : c.memories) {
            const M20kMapping map = model_.m20k(m);
            j["memories"][m.name] = {
                {"width_bits", m.width_bits},
                {"depth", m.depth},
                {"m20k_mode", std::to_string(map.depth_mode) + "x" + std::to_string(map.width_mode)},
                {"m20k_blocks", map.blocks}};
        }
        j["static_share_w"] = model_.static_share_w(r);
        blocks[c.block] = j;
    }
    return {{"blocks", blocks},
            {"total", total.to_json()},
            {"device",
             {{"aluts", t_("device.aluts")}, {"m20k_blocks", t_("device.m20k_blocks")}, {"dsps", t_("device.dsps")}}},
            {"technology", t_.file()}};
}

}  // namespace orbvp
