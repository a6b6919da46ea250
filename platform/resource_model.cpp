#include "platform/resource_model.hpp"

#include <yaml-cpp/yaml.h>

#include "modules/feature_detection/moments_kernel.hpp"
#include "tlm/energy_table.hpp"

namespace orbvp {

nlohmann::json resource_estimate(const Soc& soc, const std::string& tech) {
    const YAML::Node root = YAML::LoadFile(tech);
    const YAML::Node r = root["resources"];
    auto k = [&](const char* key) {
        if (!r || !r[key]) throw TechnologyFileError(tech, 0, std::string("resources.") + key, "missing coefficient");
        return r[key].as<double>();
    };
    const AccelConfig& a = soc.cfg.accel;
    const OrbAccelerator& orb = soc.orb;
    const double n2 = double(a.orb.orientation.word_length) * a.orb.orientation.word_length;
    // Registers of a register bank window: 8 bits per pixel.
    const double rb3_side = 2.0 * a.lb3_half + 1;
    const double rb1 = 31.0 * 31 * 8, rb2 = 7.0 * 7 * 8, rb3 = rb3_side * rb3_side * 8;
    nlohmann::json blocks;
    auto put = [&](const std::string& name, double aluts, double regs, double bram, double dsps) {
        blocks[name] = {{"aluts", std::llround(aluts)}, {"registers", std::llround(regs)},
                        {"bram_bytes", std::llround(bram)}, {"dsps", std::llround(dsps)}};
    };
    put("dma", k("dma_aluts"), k("dma_registers"), double(orb.input_buffer.size() + orb.output_buffer.size()), 0);
    put("resize", k("resize_aluts"), k("resize_registers"), double(orb.resize.storage_bytes()), k("resize_dsps"));
    put("feature_detection", k("fast_aluts") + k("moments_aluts_per_disc_pixel") * disc_pixel_count(),
        k("fast_registers") + k("moments_registers") + rb1,
        double(orb.detection.storage_bytes() + orb.ram3.size()), 0);
    put("orientation", k("orientation_aluts_base") + k("orientation_aluts_per_n2") * n2,
        k("orientation_registers_base") + k("orientation_registers_per_n2") * n2, double(orb.ram2.size()),
        k("orientation_dsps"));
    put("gaussian", k("gaussian_aluts_per_tap") * 14, k("gaussian_registers") + rb2,
        double(orb.gaussian.storage_bytes()), 0);
    put("descriptor", k("descriptor_aluts_per_test_port") * a.descriptor_tests_per_cycle,
        k("descriptor_registers") + rb3, double(orb.descriptor.storage_bytes()), k("descriptor_dsps"));
    put("control_unit", k("control_aluts"), k("control_registers"), double(orb.imem.size()), 0);
    put("ram1", 0, 0, double(orb.ram1.size()), 0);
    nlohmann::json total = {{"aluts", 0}, {"registers", 0}, {"bram_bytes", 0}, {"dsps", 0}};
    for (auto& [name, b] : blocks.items())
        for (auto& [key, v] : b.items()) total[key] = total[key].get<long long>() + v.get<long long>();
    return {{"blocks", blocks}, {"total", total}, {"technology", tech}};
}

}  // namespace orbvp
