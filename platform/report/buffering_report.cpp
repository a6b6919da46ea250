#include "platform/report/buffering_report.hpp"

namespace orbvp {

nlohmann::json buffering_report(const SocConfig& c, const nlohmann::json& resources, const nlohmann::json& modules,
                                double latency_ms, double frames) {
    const bool whole = c.accel.descriptor.whole_image();
    std::vector<std::string> buffers =
        whole ? std::vector<std::string>{"lb2", "image_ram"} : std::vector<std::string>{"lb2", "lb3"};
    if (c.accel.descriptor.decoupled()) buffers.push_back("patch_buffer");
    const nlohmann::json& blocks = resources.at("blocks");
    double bram = 0, m20k = 0, m20k_bytes = 0, registers = 0;
    for (const auto& b : buffers) {
        const nlohmann::json& r = blocks.at(b);
        bram += r.at("bram_bytes").get<double>();
        m20k += r.at("m20k_blocks").get<double>();
        m20k_bytes += r.at("m20k_bytes").get<double>();
        registers += r.at("registers").get<double>();
    }
    if (whole) registers += blocks.at("descriptor").at("parts").at("rb3").at("registers").get<double>();
    double hold = 0;
    for (const char* lb : {"lb2", "lb3"})
        if (modules.contains(lb)) hold = std::max(hold, modules[lb]["activity"]["hold_cycles"].get<double>());
    const char* choice = whole ? "whole_image" : c.accel.descriptor.decoupled() ? "decoupled" : "synchronized";
    return {{key_of(&DescriptorParams::buffering), choice},
            {"buffers", buffers},
            {"bram_bytes", bram},
            {"m20k_blocks", m20k},
            {"m20k_bytes", m20k_bytes},
            {"registers", registers},
            {"stream_hold_cycles_per_frame", hold / frames},
            {"latency_ms", latency_ms}};
}

}  // namespace orbvp
