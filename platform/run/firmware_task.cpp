#include "platform/run/firmware_task.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "modules/common/feature_record.hpp"
#include "modules/control_unit/register_map.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/soc/arm_core.hpp"
#include "platform/soc/iss/arm_iss.hpp"

namespace orbvp {

namespace {

port::FirmwareJob firmware_job(const TaskContext& t) {
    const sw::FrameTaskConfig& s = t.standard;
    port::FirmwareJob j{};
    j.frames = std::uint32_t(s.frames);
    j.camera_base = std::uint32_t(s.camera_base);
    j.orb_regs = std::uint32_t(SocConfig::kOrbRegsBase);
    j.orb_imem = std::uint32_t(SocConfig::kOrbImemBase);
    j.width = std::uint32_t(s.job.width);
    j.height = std::uint32_t(s.job.height);
    j.stride = std::uint32_t(s.job.stride);
    j.out_addr = std::uint32_t(s.job.out_addr);
    j.out_capacity = std::uint32_t(s.job.out_capacity);
    j.threshold = std::uint32_t(s.job.threshold);
    j.levels = std::uint32_t(s.job.levels);
    j.max_per_level = std::uint32_t(s.job.max_per_level);
    j.slam_max_distance = std::uint32_t(t.config.sw.slam_max_distance);
    j.per_level = s.job.per_level ? 1 : 0;
    j.irq_timeout_s = s.job.irq_timeout_s;
    j.slam_search_radius = t.config.sw.slam_search_radius;
    for (std::size_t k = 0; k < t.level_scale.size() && k < std::size_t(port::kMaxLevels); ++k)
        j.level_scale[k] = t.level_scale[k];
    return j;
}

sw::FrameReport frame_report(const ArmIss& iss, std::uint32_t address, const std::vector<LevelSize>& sizes) {
    port::FirmwareFrame f;
    iss.read_ram(address, &f, sizeof f);
    if (f.levels > std::uint32_t(port::kMaxLevels) || f.status > std::uint32_t(sw::FrameStatus::Dropped))
        throw IssFault("the firmware reported a malformed frame at local RAM " + std::to_string(address));
    sw::FrameReport r;
    r.index = int(f.index);
    r.status = sw::FrameStatus(f.status);
    r.start_s = f.start_s;
    r.end_s = f.end_s;
    r.tracked_s = f.tracked_s;
    r.software_s = f.software_s;
    r.result.status = f.result_status;
    r.result.error_code = f.error_code;
    r.result.timed_out = f.timed_out != 0;
    r.result.interrupt_s = f.interrupt_s;
    r.result.cycles = f.cycles;
    r.result.features_per_level.assign(f.features_per_level, f.features_per_level + f.levels);
    r.result.dropped_per_level.assign(f.dropped_per_level, f.dropped_per_level + f.levels);
    r.result.features.resize(f.feature_count);
    if (f.feature_count) iss.read_ram(f.features, r.result.features.data(), f.feature_count * sizeof(Feature));
    r.tracking.features = f.tracking_features;
    r.tracking.matches = f.tracking_matches;
    r.tracking.mean_distance = f.tracking_mean_distance;
    r.tracking.distances = f.tracking_distances;
    if (f.orb_stages) {
        port::FirmwareOrbStages stages;
        iss.read_ram(f.orb_stages, &stages, sizeof stages);
        for (std::uint32_t k = 0; k < f.levels && k < sizes.size(); ++k) {
            sw::MeasuredLevel& l = r.measured_levels.emplace_back();
            l.pixels = std::uint64_t(sizes[k].width) * std::uint64_t(sizes[k].height);
            std::copy(stages.instructions[k], stages.instructions[k] + port::kOrbStages, l.instructions.begin());
        }
    }
    return r;
}

std::vector<LevelSize> level_sizes(const TaskContext& t) {
    const OrbConfig& o = t.config.accel.orb;
    return pyramid_sizes(t.standard.job.width, t.standard.job.height, o.pyramid_levels, o.pyramid_scale);
}

// extractor.engine=arm: the reference model's configuration for the kernels on the ARM.
port::FirmwareOrbJob firmware_orb_job(const TaskContext& t) {
    const OrbConfig& o = t.config.accel.orb;
    port::FirmwareOrbJob j{};
    j.resize_rule = std::uint32_t(o.pyramid_rule);
    j.fast_threshold = std::uint32_t(o.fast_threshold);
    j.border = std::uint32_t(o.features_border);
    j.max_per_level = std::uint32_t(o.features_max_per_level);
    j.word_length = std::uint32_t(o.orientation.word_length);
    j.frac_bits = std::uint32_t(o.orientation.frac_bits);
    j.gaussian_kernel = std::uint32_t(o.gaussian_kernel);
    j.rotation = std::uint32_t(o.descriptor_rotation);
    j.polarity = std::uint32_t(o.descriptor_polarity);
    j.pyramid_scale = o.pyramid_scale;
    const std::vector<LevelSize> sizes = level_sizes(t);
    for (std::size_t k = 0; k < sizes.size(); ++k) {
        j.level_width[k] = sizes[k].width;
        j.level_height[k] = sizes[k].height;
    }
    for (std::size_t i = 0; i < o.pattern.size(); ++i) {
        const PointPair& p = o.pattern[i];
        j.pattern[i][0] = std::int8_t(p.x1);
        j.pattern[i][1] = std::int8_t(p.y1);
        j.pattern[i][2] = std::int8_t(p.x2);
        j.pattern[i][3] = std::int8_t(p.y2);
    }
    return j;
}

}  // namespace

std::string firmware_path(const SocConfig& cfg) {
    if (!cfg.sw.cpu_firmware.empty()) return cfg.sw.cpu_firmware;
    return cfg.software_orb() ? ORBVP_SOFTWARE_ORB_ELF : ORBVP_FIRMWARE_ELF;
}

void check_firmware_run(const ParamSet& p, const SocConfig& cfg) {
    if (!cfg.sw.cpu_iss) return;
    if (cfg.software_orb() && !cfg.accel.orb.selection.raster())
        throw p.invalid(key_of(&SelectionConfig::selection),
                        "raster with cpu.model=iss and extractor.engine=arm (the ARM's ORB firmware keeps the first "
                        "features.max_per_level corners of a level)");
    const std::string& key = key_of(&sw::SoftwareConfig::cpu_firmware);
    const std::string path = firmware_path(cfg);
    if (path.empty())
        throw p.invalid(key, std::string("an ARM ELF: this build has no bundled ") +
                                 (cfg.software_orb() ? "software ORB firmware for extractor.engine=arm" : "firmware") +
                                 " (arm-none-eabi-g++ and its libstdc++ were not found when it was configured)");
    try {
        const ElfImage image(path);
        if (image.entry() >= IssConfig().ram_bytes) throw std::runtime_error(path + ": entry outside local RAM");
    } catch (const std::exception& e) {
        throw p.invalid(key, std::string("a loadable firmware ELF: ") + e.what());
    }
}

void check_firmware_frame(const SocConfig& cfg, int width, int height) {
    if (!cfg.sw.cpu_iss || !cfg.software_orb()) return;
    const OrbConfig& o = cfg.accel.orb;
    std::uint64_t images = std::uint64_t(width) * std::uint64_t(height);
    for (const LevelSize& l : pyramid_sizes(width, height, o.pyramid_levels, o.pyramid_scale))
        images += 2 * std::uint64_t(l.width) * std::uint64_t(l.height);
    std::uint64_t image_end = 0;
    const ElfImage firmware(firmware_path(cfg));
    for (const ElfSegment& s : firmware.segments())
        image_end = std::max<std::uint64_t>(image_end, std::uint64_t(s.address) + s.memory_bytes);
    const std::uint64_t ram = IssConfig().ram_bytes, room = ram > image_end ? ram - image_end : 0;
    if (images > room)
        throw std::invalid_argument(std::to_string(width) + "x" + std::to_string(height) +
                                    ": ORB in software on the ISS (cpu.model=iss, extractor.engine=arm) holds the "
                                    "frame and each level "
                                    "twice, " +
                                    std::to_string(images >> 10) + " KiB, and the core's local RAM has " +
                                    std::to_string(room >> 10) + " KiB beside the firmware");
}

void run_firmware(TaskContext& t) {
    auto* core = dynamic_cast<ArmCore*>(&t.io);
    if (!core) throw std::logic_error("cpu.model=iss needs the SoC's cpu0");
    const SocConfig& cfg = t.config;
    std::unique_ptr<ArmIss> iss;
    CorePort port(firmware_job(t), {[core] { return std::uint64_t(std::llround(core->now_seconds() * 1e12)); },
                                    [&iss] { return iss ? iss->instructions() : 0; }});
    IssConfig ic;
    ic.cpi = cfg.sw.cpu_cpi;
    ic.clock_hz = cfg.sw.cpu_clock_hz;
    ic.runaway_instructions = std::uint64_t(cfg.sw.cpu_runaway_instructions);
    if (cfg.software_orb()) port.set_orb_job(firmware_orb_job(t));
    iss = std::make_unique<ArmIss>(*core, port, ic);
    iss->load(ElfImage(firmware_path(cfg)));
    iss->map_device(SocConfig::kOrbRegsBase, SocConfig::kOrbRegsSize);
    iss->map_device(SocConfig::kOrbImemBase, 0x1000);  // the Instruction Memory's page: its target refuses the rest
    iss->map_device(SocConfig::kCameraRegsBase, 0x1000);
    // With output.path=l2 the records are in the core's L2: the output buffer's pages are read
    // through the core (its L2 first), the rest of DDR directly.
    const std::uint64_t ddr_end = cfg.ddr_base + cfg.ddr_bytes();
    std::uint64_t l2_from = ddr_end, l2_to = ddr_end;
    if (cfg.accel.paths.output_l2()) {
        constexpr std::uint64_t kPage = 0x1000;
        l2_from = cfg.output_buffer() & ~(kPage - 1);
        l2_to = std::min(
            ddr_end, (cfg.output_buffer() + std::uint64_t(cfg.output_capacity()) * kFeatureRecordBytes + kPage - 1) &
                         ~(kPage - 1));
    }
    iss->map_memory(cfg.ddr_base, l2_from - cfg.ddr_base);
    iss->map_memory(l2_from, l2_to - l2_from, false);
    iss->map_memory(l2_to, ddr_end - l2_to);
    std::uint64_t before = 0;
    const std::vector<LevelSize> sizes = level_sizes(t);
    auto write_console = [&] {
        if (t.console_log.empty()) return;
        std::ofstream(t.console_log, std::ios::binary) << port.console();
    };
    try {
        iss->run([&](std::uint32_t address) {
            sw::FrameReport r = frame_report(*iss, address, sizes);
            r.cpu_instructions = iss->instructions() - before;
            before = iss->instructions();
            t.record(r);
        });
    } catch (...) {
        write_console();
        throw;
    }
    write_console();
    Verbosity::say(0,
                   "cpu0: the firmware executed %llu instructions; the ISS ran them at %.1f M instructions/s of host "
                   "time\n",
                   static_cast<unsigned long long>(iss->instructions()),
                   iss->emulation_seconds() > 0 ? double(iss->instructions()) / iss->emulation_seconds() * 1e-6 : 0.0);
    if (port.exit_code() == port::EXIT_FAILURE_CODE)
        throw std::runtime_error("the firmware failed; the console's last lines:\n" + port.console_tail(5));
    t.skipped_frames = int(port.exit_code());
}

}  // namespace orbvp
