#include "sw/firmware/firmware_frames.hpp"

#include <cstdio>
#include <exception>
#include <vector>

#include "sw/firmware/bare_metal_bus.hpp"

extern "C" [[noreturn]] void firmware_exit(int code);

namespace orbvp::fw {

sw::FrameTaskConfig task_config(const port::FirmwareJob& j) {
    sw::FrameTaskConfig c;
    c.frames = int(j.frames);
    c.camera_base = j.camera_base;
    c.job.width = int(j.width);
    c.job.height = int(j.height);
    c.job.stride = int(j.stride);
    c.job.out_addr = j.out_addr;
    c.job.out_capacity = int(j.out_capacity);
    c.job.threshold = int(j.threshold);
    c.job.levels = int(j.levels);
    c.job.max_per_level = int(j.max_per_level);
    c.job.irq_timeout_s = j.irq_timeout_s;
    c.job.per_level = j.per_level != 0;
    return c;
}

sw::SlamFrontend frontend(const port::FirmwareJob& j) {
    return sw::SlamFrontend(std::vector<double>(j.level_scale, j.level_scale + j.levels), j.slam_search_radius,
                            int(j.slam_max_distance));
}

void send_report(const sw::FrameReport& r, const port::FirmwareOrbStages* stages) {
    port::FirmwareFrame f{};
    f.index = std::uint32_t(r.index);
    f.status = std::uint32_t(r.status);
    f.result_status = r.result.status;
    f.error_code = r.result.error_code;
    f.timed_out = r.result.timed_out;
    f.levels = std::uint32_t(r.result.features_per_level.size());
    for (std::uint32_t k = 0; k < f.levels && k < std::uint32_t(port::kMaxLevels); ++k) {
        f.features_per_level[k] = r.result.features_per_level[k];
        f.dropped_per_level[k] = r.result.dropped_per_level[k];
    }
    f.feature_count = std::uint32_t(r.result.features.size());
    f.features = std::uint32_t(reinterpret_cast<std::uintptr_t>(r.result.features.data()));
    f.cycles = r.result.cycles;
    f.tracking_distances = r.tracking.distances;
    f.tracking_features = r.tracking.features;
    f.tracking_matches = r.tracking.matches;
    f.tracking_mean_distance = r.tracking.mean_distance;
    f.start_s = r.start_s;
    f.end_s = r.end_s;
    f.interrupt_s = r.result.interrupt_s;
    f.tracked_s = r.tracked_s;
    f.software_s = r.software_s;
    f.orb_stages = std::uint32_t(reinterpret_cast<std::uintptr_t>(stages));
    port_write(port::REPORT, std::uint32_t(reinterpret_cast<std::uintptr_t>(&f)));
}

void run_and_exit(const std::function<int()>& task) {
    try {
        const int skipped = task();
        std::printf("orbvp firmware: done, %d frames skipped\n", skipped);
        std::fflush(stdout);
        firmware_exit(skipped);
    } catch (const std::exception& e) {
        std::printf("orbvp firmware: %s\n", e.what());
        std::fflush(stdout);
        firmware_exit(int(port::EXIT_FAILURE_CODE));
    }
}

}  // namespace orbvp::fw
