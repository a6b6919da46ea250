#include "platform/report/report_frames.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "platform/report/command_report.hpp"
#include "platform/report/measured_orb_report.hpp"

namespace orbvp {

ReportFrames::ReportFrames(std::string scratch) : scratch_(std::move(scratch)), out_(scratch_, std::ios::binary) {
    if (!out_) throw std::runtime_error(scratch_ + ": cannot write");
}

ReportFrames::~ReportFrames() {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(scratch_, ec);  // gone already after write_report()
}

void ReportFrames::add(const RecordedFrame& r, std::size_t position, const std::vector<FrameTimeline>& timelines,
                       const SocConfig& cfg, const PowerModel& power, const std::vector<std::string>& sources) {
    const double period_s = 1.0 / cfg.accel.clock_hz, camera_period_s = 1.0 / cfg.camera_fps;
    const double latency_s = r.latency_s();
    nlohmann::json e = {
        {"index", r.index},
        {"status", sw::status_name(r.status)},
        {"source", sources.at(std::size_t(r.index))},
        {"latency_ms", latency_s * 1e3},
        {"readback_ms", (r.end_s - r.result.interrupt_s) * 1e3},
        {"accelerator_cycles", r.result.cycles},
        {"accelerator_ms", double(r.result.cycles) * period_s * 1e3},
        {"features_per_level", r.result.features_per_level},
        {"dropped_per_level", r.result.dropped_per_level},
        {"tracked_matches", r.tracking.matches},
        {"tracking_ms", (r.tracked_s - r.end_s) * 1e3},
        {"descriptor_distances", r.tracking.distances},
        {"cpu_active_ms", r.cpu_active_s() * 1e3},
        {"energy_mj", power.frame_energy(r.event_pj, latency_s, r.cpu_active_s(), latency_s).total() * 1e3},
        {"energy_camera_rate_mj",
         power.frame_energy(r.event_pj, latency_s, r.cpu_active_s(), std::max(camera_period_s, latency_s)).total() *
             1e3},
        // A run whose Control Unit ran other frames than the ARM reported is refused by run_report.
        {"commands", position < timelines.size() ? commands_json(timelines[position]) : nlohmann::json::array()}};
    if (cfg.sw.cpu_iss) e["cpu_instructions"] = r.cpu_instructions;  // measured on the ISS
    if (!r.measured_levels.empty()) e["cpu_stage_instructions"] = measured_levels_json(r);
    if (r.status != sw::FrameStatus::Ok)  // what the driver read before it reset the accelerator
        e["fault"] = {{"status_register", r.result.status},
                      {"error_code", r.result.error_code},
                      {"error", sw::error_code_name(r.result.error_code)},
                      {"interrupt", !r.result.timed_out},
                      {"recovery", "SOFT_RESET"}};
    // As dump(2) writes an element of the document's frames[]: four spaces deeper than alone.
    const std::string text = e.dump(2);
    out_ << (count_++ ? ",\n    " : "\n    ");
    for (char c : text) {
        out_ << c;
        if (c == '\n') out_ << "    ";
    }
}

void ReportFrames::write_report(const std::string& path, nlohmann::json report) {
    report["frames"] = nlohmann::json::array();
    const std::string text = report.dump(2) + "\n";
    const std::string slot = "\n  \"frames\": []";
    const std::size_t at = text.find(slot);
    if (at == std::string::npos) throw std::logic_error("report.json: no frames[] in the document");
    out_.close();
    if (!out_) throw std::runtime_error(scratch_ + ": cannot write");
    std::ofstream file(path, std::ios::binary);
    file.write(text.data(), std::streamsize(at + slot.size() - 1));  // up to the '['
    if (count_) {
        std::ifstream entries(scratch_, std::ios::binary);
        file << entries.rdbuf() << "\n  ";
    }
    file << text.substr(at + slot.size() - 1);  // "]" and the rest
    file.close();
    if (!file) throw std::runtime_error(path + ": cannot write");
    std::filesystem::remove(scratch_);
}

}  // namespace orbvp
