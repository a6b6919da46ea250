#include "platform/report/run_report.hpp"

#include <cstdio>
#include <filesystem>

#include "platform/host/version.hpp"
#include "platform/power/power_model.hpp"
#include "platform/report/buffering_report.hpp"
#include "platform/report/measured_orb_report.hpp"

namespace orbvp {

nlohmann::json run_report(const RunFacts& f) {
    const SocConfig& c = f.cfg;
    const Soc& soc = f.soc;
    const double n = double(std::max<std::size_t>(f.frames.size(), 1));
    const PowerModel power(c, soc, f.tech);
    const nlohmann::json resources = power.resources_json();
    const OrbAccelerator& orb = soc.orb;
    const double camera_period_s = 1.0 / c.camera_fps;

    // Latency and features are the good frames' (a failed frame's "latency" is its timeout or
    // its error); energy and CPU time are every frame's, since a failed frame cost them too.
    double latency_sum = 0, features_sum = 0, cpu_sum = 0;
    std::size_t good = 0;
    nlohmann::json faults = {{"frames", 0},
                             {"error", 0},
                             {"timeout", 0},
                             {"dropped", 0},
                             {"injected",
                              {{"dma_error", f.faults_injected.dma_error},
                               {"irq_drop", f.faults_injected.irq_drop},
                               {"camera_overrun", f.faults_injected.camera_overrun}}}};
    for (const auto& r : f.frames) {
        cpu_sum += r.cpu_active_s();
        if (r.status != sw::FrameStatus::Ok) {
            faults["frames"] = faults["frames"].get<int>() + 1;
            faults[sw::status_name(r.status)] = faults[sw::status_name(r.status)].get<int>() + 1;
            continue;
        }
        latency_sum += r.latency_s();
        ++good;
    }
    const double latency_s = latency_sum / double(std::max<std::size_t>(good, 1)), cpu_s = cpu_sum / n;
    // Clock cycles a block's clock runs per frame: the whole period unless gated when idle.
    const double clocked_full_s = latency_s,
                 clocked_camera_s = power.clock_gated_when_idle() ? latency_s : std::max(camera_period_s, latency_s);

    // Per block over the run: busy and stall cycles, activity, energy per frame.
    nlohmann::json modules;
    const std::vector<BlockActivity> total = capture_activity(soc);
    for (const BlockActivity& b : total) {
        nlohmann::json events;
        for (const auto& ev : b.activity.entries()) events[ev.event] = ev.count;
        modules[b.name] = {{"busy_cycles", b.busy_cycles},
                           {"activity", events},
                           {"energy_per_frame_mj", power.event_pj(b) / n * 1e-9}};
        if (resources["blocks"].contains(b.name)) {
            modules[b.name]["clocked_power_w"] = power.clocked_w(b.name);
            modules[b.name]["clocked_energy_per_frame_mj"] = power.clocked_w(b.name) * clocked_full_s * 1e3;
            modules[b.name]["clocked_energy_per_frame_camera_rate_mj"] =
                power.clocked_w(b.name) * clocked_camera_s * 1e3;
            modules[b.name]["static_share_w"] = power.static_share_w(b.name);
        }
    }
    for (const AcceleratorBlock* b : orb.blocks()) {
        nlohmann::json causes = nlohmann::json::object();
        for (const auto& e : b->stalls().entries()) causes[e.event] = e.count;
        modules[b->basename()]["stall_cycles"] = b->stall_cycles();
        modules[b->basename()]["stall_cycles_by_cause"] = causes;
    }
    if (orb.ram1_ports) {  // none with input.path=ddr_stream
        modules["ram1"]["ports"] = orb.ram1_ports->ports();
        modules["ram1"]["port_conflicts"] = orb.ram1_ports->conflicts();
        modules["ram1"]["port_conflict_cycles"] = orb.ram1_ports->conflict_cycles();
    }
    modules["control_unit"]["commands"] = orb.control_unit.commands_executed();
    modules["control_unit"]["hold_cycles"] = orb.control_unit.hold_cycles();
    modules["control_unit"]["detection_wait_cycles"] = orb.control_unit.detection_wait_cycles();
    modules["control_unit"]["input_wait_cycles"] = orb.control_unit.input_wait_cycles();

    // frames[] is ReportFrames' (written as the frames arrive).
    const std::vector<FrameTimeline>& timelines = orb.control_unit.timelines();
    // With extractor.engine=arm the accelerator runs no frame, so frames have no commands.
    if (!timelines.empty() && timelines.size() != f.frames.size())
        throw std::logic_error("the Control Unit ran " + std::to_string(timelines.size()) +
                               " frames, the ARM reported " + std::to_string(f.frames.size()));
    for (const auto& r : f.frames) features_sum += double(r.features);
    // Mean frame: the run's activity over its frames. At full rate a frame takes its latency (the
    // ARM works on the previous one meanwhile); at camera rate the camera period, idle after.
    const EnergyBreakdown full = power.frame_energy(total, latency_s * n, cpu_s * n, latency_s * n);
    const double camera_s = std::max(camera_period_s, latency_s);
    const EnergyBreakdown cam = power.frame_energy(total, latency_s * n, cpu_s * n, camera_s * n);
    auto per_frame = [&](EnergyBreakdown e) {
        e.events /= n;
        e.clocked /= n;
        e.device_static /= n;
        e.ddr_background /= n;
        e.cpu /= n;
        return e;
    };
    const EnergyBreakdown full_frame = per_frame(full), cam_frame = per_frame(cam);
    const double energy_j = full_frame.total();
    nlohmann::json summary = {
        {"frames", f.frames.size()},
        {"latency_ms", latency_s * 1e3},
        {"throughput_fps", latency_s > 0 ? 1.0 / latency_s : 0.0},
        {"energy_per_frame_mj", energy_j * 1e3},
        {"energy_per_frame_camera_rate_mj", cam_frame.total() * 1e3},
        {"accelerator_energy_per_frame_mj", full_frame.accelerator() * 1e3},
        {"dynamic_energy_per_frame_mj", (full_frame.events + full_frame.clocked) * 1e3},
        {"energy_breakdown_mj", {{"full_rate", full_frame.to_json_mj()}, {"camera_rate", cam_frame.to_json_mj()}}},
        {"static_power_w", power.static_w()},
        {"clocked_power_w", power.clocked_w()},
        {"ddr_background_power_w", power.ddr_background_w()},
        {"cpu_active_power_w", power.cpu_active_w()},
        {"cpu_idle_power_w", power.cpu_idle_w()},
        {"cpu_active_ms", cpu_s * 1e3},
        {"avg_power_w", latency_s > 0 ? energy_j / latency_s : 0.0},
        {"camera_rate_power_w", cam_frame.total() / camera_s},
        {"features_per_frame", features_sum / double(std::max<std::size_t>(good, 1))},
        {"faults", faults},
        {"skipped_frames", f.skipped_frames},
        // Frames completed per simulated second at the camera: the camera delivered every frame
        // of the scenario at camera.fps and the task finished those it did not skip.
        {"sustained_fps",
         c.camera_fps * double(f.frames.size()) / double(f.frames.size() + std::size_t(f.skipped_frames))},
        {"camera_fps", c.camera_fps},
        {"simulation_wall_s", f.wall_seconds},
        {"simulation_ms_per_frame", f.wall_seconds * 1e3 / n},
        {"frame_decode_ms_per_frame", f.decode_seconds * 1e3 / n},
        {"frame_decode_wait_ms_per_frame", f.decode_wait_seconds * 1e3 / n},
        {"output_write_ms_per_frame", f.output_write_seconds * 1e3 / n},
        {"paper_targets",
         {{"latency_ms", 14.8},
          {"throughput_fps", 67},
          {"energy_per_frame_mj", 68},
          {"aluts", 25648},
          {"registers", 21791},
          {"bram_bytes", 1180000},
          {"dsps", 8}}}};
    if (c.sw.cpu_iss && c.software_orb()) summary["software_orb_measured"] = measured_software_orb(f.frames);
    nlohmann::json bus = nlohmann::json::array();
    // Each initiator's share of the bytes moved and of the time the channels were held.
    double all_bytes = 0, all_bus_s = 0;
    for (unsigned p = 0; p < soc.bus.initiator_count(); ++p) {
        all_bytes += double(soc.bus.stats(p).bytes);
        all_bus_s += soc.bus.stats(p).bus_time.to_seconds();
    }
    for (unsigned p = 0; p < soc.bus.initiator_count() && p < Soc::initiator_names().size(); ++p) {
        const AxiPortStats& s = soc.bus.stats(p);
        bus.push_back({{"initiator", Soc::initiator_names()[p]},
                       {"transactions", s.transactions},
                       {"reads", s.reads},
                       {"writes", s.writes},
                       {"bytes", s.bytes},
                       {"beats", s.beats},
                       {"stall_ns", s.stall_time.to_seconds() * 1e9},
                       {"bus_ns", s.bus_time.to_seconds() * 1e9},
                       {"byte_share", all_bytes > 0 ? double(s.bytes) / all_bytes : 0.0},
                       {"bus_share", all_bus_s > 0 ? s.bus_time.to_seconds() / all_bus_s : 0.0}});
    }
    if (!bus.empty()) bus[0]["dmi_read_bytes"] = soc.cpu0.dmi_bytes();  // cpu0's reads that bypassed the bus
    const DdrStats& ds = soc.ddr.timing().stats();
    const nlohmann::json memory = {{"bus_clock_hz", c.accel.bus_clock_hz},
                                   {"ddr_peak_bytes_per_s", soc.ddr.timing().peak_bytes_per_second()},
                                   {"ddr_row_hits", ds.row_hits},
                                   {"ddr_row_empty", ds.row_empty},
                                   {"ddr_row_conflicts", ds.row_conflicts},
                                   {"ddr_data_busy_ns", ds.data_busy.to_seconds() * 1e9},
                                   {"traffic_bursts", soc.traffic.bursts()},
                                   {"ddr_read_bytes", soc.ddr.read_bytes()},
                                   {"ddr_write_bytes", soc.ddr.write_bytes()}};
    // The ARM's L2 (output.path=l2: the records arrive through the ACP, the core reads them there).
    nlohmann::json l2 = {{"lines_held", soc.l2.lines_held()}, {"cpu_read_bytes", soc.cpu0.l2_bytes()}};
    for (const auto& e : soc.l2.activity().entries()) l2[e.event] = e.count;
    return {{"schema_version", kReportSchemaVersion},
            {"orbvp_version", orbvp_version()},
            {"scenario", f.scenario.path},
            {"summary", summary},
            {"modules", modules},
            {"bus", bus},
            {"memory", memory},
            {"l2", l2},
            {"resources", resources},
            {"buffering", buffering_report(c, resources, modules, latency_s * 1e3, n)},
            {"technology", {{"file", f.tech.file()}, {"name", f.tech.name()}, {"coefficients", f.tech.to_json()}}},
            {"register_map", orb.control_unit.bank().to_json()},
            {"parameters", f.scenario.params.to_json()},
            {"parameter_origins", [&] {
                 nlohmann::json o;
                 for (const auto& s : f.scenario.params.specs()) o[s.key] = s.origin;
                 return o;
             }()}};
}

std::string frame_trace_csv(const RunFacts& f) {
    std::string out =
        "frame,start_ms,interrupt_ms,readback_done_ms,latency_ms,accelerator_cycles,features,tracked_matches\n";
    char line[160];
    for (const auto& r : f.frames) {
        std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%.6f,%.6f,%llu,%zu,%d\n", r.index, r.start_s * 1e3,
                      r.result.interrupt_s * 1e3, r.end_s * 1e3, r.latency_s() * 1e3,
                      (unsigned long long)r.result.cycles, r.features, r.tracking.matches);
        out += line;
    }
    return out;
}

}  // namespace orbvp
