#include "sw/frame_task.hpp"

namespace orbvp::sw {

const char* status_name(FrameStatus s) {
    switch (s) {
    case FrameStatus::Ok: return "ok";
    case FrameStatus::Error: return "error";
    case FrameStatus::Timeout: return "timeout";
    case FrameStatus::Dropped: return "dropped";
    }
    return "?";
}

FrameReport process_frame(BusIo& io, OrbDriver& driver, CameraDriver& camera, SlamFrontend& frontend,
                          const OrbFrameJob& job, const FrontendCost& cost, int index) {
    FrameReport rep;
    rep.index = index;
    rep.start_s = io.now_seconds();
    rep.result = driver.process(job);
    rep.end_s = io.now_seconds();
    const bool overran = camera.overran();  // read every frame, so an overrun belongs to this one
    if (rep.result.timed_out) rep.status = FrameStatus::Timeout;
    else if (!rep.result.ok()) rep.status = FrameStatus::Error;
    else if (overran) rep.status = FrameStatus::Dropped;
    if (rep.status != FrameStatus::Ok) {
        rep.result.features.clear();  // not to be trusted: nothing of it reaches the front end
        driver.recover();
    } else {
        rep.tracking = frontend.track(rep.result.features);
        io.compute(std::uint64_t(cost.cycles_per_feature * double(rep.tracking.features) +
                                 cost.cycles_per_distance * double(rep.tracking.distances)));
    }
    rep.tracked_s = io.now_seconds();
    return rep;
}

int run_frame_task(BusIo& io, OrbDriver& driver, SlamFrontend& frontend, const FrameTaskConfig& cfg,
                   const std::function<void(const FrameReport&)>& on_frame) {
    driver.probe();
    if (!cfg.job.per_level) driver.load_program(cfg.job.levels);  // per level: a program each level
    CameraDriver camera(io, cfg.camera_base);
    for (int done = 0; done < cfg.frames;) {
        const CameraFrame frame = camera.next();
        OrbFrameJob job = cfg.job;
        job.frame_addr = frame.buffer_addr;
        const FrameReport rep = process_frame(io, driver, camera, frontend, job, cfg.frontend_cost, frame.index);
        on_frame(rep);
        done = rep.index + 1;
    }
    return camera.skipped();
}

}  // namespace orbvp::sw
