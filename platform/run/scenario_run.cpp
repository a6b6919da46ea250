#include "platform/run/scenario_run.hpp"

#include <cmath>

#include "platform/run/firmware_task.hpp"

namespace orbvp {

sw::OrbDriver TaskContext::driver() const {
    return sw::OrbDriver(io, SocConfig::kOrbRegsBase, SocConfig::kOrbImemBase);
}
sw::CameraDriver TaskContext::camera() const { return sw::CameraDriver(io, standard.camera_base); }
sw::SlamFrontend TaskContext::frontend() const {
    return sw::SlamFrontend(level_scale, config.sw.slam_search_radius, config.sw.slam_max_distance);
}

void standard_frame_task(TaskContext& t) {
    if (t.config.sw.cpu_iss) {  // the same task as ARM machine code: sw/firmware
        run_firmware(t);
        return;
    }
    sw::SlamFrontend frontend = t.frontend();
    if (t.config.software_orb()) {  // the Table II baselines: the core extracts ORB itself
        const OrbExtractor orb(t.config.accel.orb);
        t.skipped_frames = sw::run_software_orb_task(t.io, orb, t.config.sw.sw_orb, frontend, t.standard, t.record);
        return;
    }
    sw::OrbDriver driver = t.driver();
    t.skipped_frames = sw::run_frame_task(t.io, driver, frontend, t.standard, t.record);
}

sw::FrameTaskConfig standard_task_config(const SocConfig& cfg, int frames, int width, int height) {
    sw::FrameTaskConfig task;
    task.frames = frames;
    task.camera_base = SocConfig::kCameraRegsBase;
    task.job.width = width;
    task.job.height = height;
    task.job.stride = width;
    task.job.out_addr = cfg.output_buffer();
    task.job.out_capacity = cfg.output_capacity();
    task.job.threshold = cfg.accel.orb.fast_threshold;
    task.job.levels = cfg.accel.orb.pyramid_levels;
    task.job.max_per_level = cfg.accel.orb.features_max_per_level;
    task.job.irq_timeout_s = cfg.sw.driver_irq_timeout_s();
    task.job.per_level = cfg.sw.driver_per_level;
    task.frontend_cost = cfg.sw.frontend;
    return task;
}

std::vector<double> level_scales(const SocConfig& cfg) {
    // Rounded through float as the reference model computes its level scales.
    std::vector<double> scale;
    for (int k = 0; k < cfg.accel.orb.pyramid_levels; ++k)
        scale.push_back(double(float(std::pow(double(float(cfg.accel.orb.pyramid_scale)), double(k)))));
    return scale;
}

}  // namespace orbvp
