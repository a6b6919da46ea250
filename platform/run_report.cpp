#include "platform/run_report.hpp"

#include <cstdio>
#include <filesystem>

#include "platform/resource_model.hpp"
#include "tlm/energy_model.hpp"

#include <yaml-cpp/yaml.h>

namespace orbvp {
namespace {

std::string technology_file(const SocConfig& c) {
    if (!c.technology.empty()) return c.technology;
    // The bundled file, found from the working directory or beside the executable's tree.
    for (const char* p : {"scenarios/tech/stratix_v.yaml", "../scenarios/tech/stratix_v.yaml"})
        if (std::filesystem::exists(p)) return p;
    throw ParamError("power.technology: the bundled scenarios/tech/stratix_v.yaml is not here; give its path");
}

}  // namespace

nlohmann::json run_report(const RunFacts& f) {
    const SocConfig& c = f.cfg;
    const Soc& soc = f.soc;
    const double period_s = 1.0 / c.accel.clock_hz;
    const double n = double(std::max<std::size_t>(f.frames.size(), 1));
    const std::string tech = technology_file(c);
    const EnergyModel energy(EnergyTable::load(tech));

    // Activity energy per block over the run, then per frame.
    nlohmann::json modules;
    double dynamic_pj = 0;
    auto account = [&](const std::string& name, const std::string& cost_block, const ActivityCounters& act,
                       std::uint64_t busy, std::uint64_t stall) {
        const Energy e = energy.energy(cost_block, act, sc_core::SC_ZERO_TIME);
        dynamic_pj += e.dynamic_pj;
        nlohmann::json events;
        for (const auto& ev : act.entries()) events[ev.event] = ev.count;
        modules[name] = {{"busy_cycles", busy},
                         {"stall_cycles", stall},
                         {"activity", events},
                         {"energy_per_frame_mj", e.dynamic_pj / n * 1e-9}};
    };
    const OrbAccelerator& orb = soc.orb;
    const nlohmann::json resources = resource_estimate(soc, tech);
    // Busy cycles x the block's logic (ALUTs, registers) x the technology's per-cycle energy.
    const YAML::Node clocked = YAML::LoadFile(tech)["clocked"];
    if (!clocked || !clocked["alut_pj_per_cycle"] || !clocked["register_pj_per_cycle"])
        throw TechnologyFileError(tech, 0, "clocked", "expected alut_pj_per_cycle and register_pj_per_cycle");
    const double alut_pj = clocked["alut_pj_per_cycle"].as<double>(), reg_pj = clocked["register_pj_per_cycle"].as<double>();
    auto add_clocked = [&](const std::string& name, std::uint64_t busy) {
        const nlohmann::json& r = resources["blocks"][name];
        const double pj = double(busy) * (r["aluts"].get<double>() * alut_pj + r["registers"].get<double>() * reg_pj);
        dynamic_pj += pj;
        modules[name]["clocked_energy_per_frame_mj"] = pj / n * 1e-9;
    };
    for (const AcceleratorBlock* b : orb.blocks()) {
        std::uint64_t stall = b->stall_cycles();
        if (b == &orb.gaussian || b == &orb.descriptor) stall += orb.cu.hold_cycles();  // the synchronized hold
        account(b->basename(), b->basename(), b->activity(), b->busy_cycles(), stall);
        add_clocked(b->basename(), b->busy_cycles());
    }
    for (const OnChipRam* m : orb.memories()) account(m->basename(), "ram", m->activity(), 0, 0);
    account("axi", "axi", soc.bus.activity(), 0, 0);
    account("ddr", "ddr", soc.ddr.activity(), 0, 0);
    modules["control_unit"] = {{"busy_cycles", orb.cu.busy_cycles()},
                               {"stall_cycles", 0},
                               {"commands", orb.cu.commands_executed()},
                               {"hold_cycles", orb.cu.hold_cycles()},
                               {"detection_wait_cycles", orb.cu.detection_wait_cycles()}};
    add_clocked("control_unit", orb.cu.busy_cycles());

    const double static_w = energy.table().block("device").static_mw * 1e-3;
    double latency_sum = 0, features_sum = 0;
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& r : f.frames) {
        const double latency_s = r.latency_s();
        latency_sum += latency_s;
        features_sum += double(r.result.features.size());
        frames.push_back({{"index", r.index},
                          {"source", f.sources.at(std::size_t(r.index))},
                          {"latency_ms", latency_s * 1e3},
                          {"readback_ms", (r.end_s - r.result.interrupt_s) * 1e3},
                          {"accelerator_cycles", r.result.cycles},
                          {"accelerator_ms", double(r.result.cycles) * period_s * 1e3},
                          {"features_per_level", r.result.features_per_level},
                          {"dropped_per_level", r.result.dropped_per_level},
                          {"tracked_matches", r.tracking.matches},
                          {"energy_mj", (static_w * latency_s + dynamic_pj / n * 1e-12) * 1e3}});
    }
    const double latency_s = latency_sum / n;
    const double energy_j = static_w * latency_s + dynamic_pj / n * 1e-12;
    nlohmann::json summary = {
        {"frames", f.frames.size()},
        {"latency_ms", latency_s * 1e3},
        {"throughput_fps", latency_s > 0 ? 1.0 / latency_s : 0.0},
        {"energy_per_frame_mj", energy_j * 1e3},
        {"dynamic_energy_per_frame_mj", dynamic_pj / n * 1e-9},
        {"static_power_w", static_w},
        {"avg_power_w", latency_s > 0 ? energy_j / latency_s : 0.0},
        {"features_per_frame", features_sum / n},
        {"skipped_frames", f.skipped_frames},
        {"camera_fps", c.camera_fps},
        {"simulation_wall_s", f.wall_seconds},
        {"simulation_ms_per_frame", f.wall_seconds * 1e3 / n},
        {"paper_targets", {{"latency_ms", 14.8}, {"throughput_fps", 67}, {"energy_per_frame_mj", 68},
                           {"aluts", 25648}, {"registers", 21791}, {"bram_bytes", 1180000}, {"dsps", 8}}}};
    nlohmann::json bus = nlohmann::json::array();
    const char* initiators[] = {"cpu0", "camera", "orb.dma"};
    for (unsigned p = 0; p < soc.bus.initiator_count() && p < 3; ++p) {
        const AxiPortStats& s = soc.bus.stats(p);
        bus.push_back({{"initiator", initiators[p]}, {"transactions", s.transactions}, {"bytes", s.bytes},
                       {"beats", s.beats}, {"stall_ns", s.stall_time.to_seconds() * 1e9}});
    }
    return {{"scenario", f.scenario.path},
            {"summary", summary},
            {"frames", frames},
            {"modules", modules},
            {"bus", bus},
            {"resources", resources},
            {"register_map", orb.cu.bank().to_json()},
            {"parameters", f.scenario.params.to_json()},
            {"parameter_origins", [&] {
                 nlohmann::json o;
                 for (const auto& s : f.scenario.params.specs()) o[s.key] = s.origin;
                 return o;
             }()}};
}

std::string frame_trace_csv(const RunFacts& f) {
    std::string out = "frame,start_ms,interrupt_ms,readback_done_ms,latency_ms,accelerator_cycles,features,tracked_matches\n";
    char line[160];
    for (const auto& r : f.frames) {
        std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%.6f,%.6f,%llu,%zu,%d\n", r.index, r.start_s * 1e3,
                      r.result.interrupt_s * 1e3, r.end_s * 1e3, r.latency_s() * 1e3, (unsigned long long)r.result.cycles, r.result.features.size(),
                      r.tracking.matches);
        out += line;
    }
    return out;
}

}  // namespace orbvp
