#include "sw/frame_task.hpp"

namespace orbvp::sw {

int run_frame_task(BusIo& io, OrbDriver& driver, SlamFrontend& frontend, const FrameTaskConfig& cfg,
                   const std::function<void(const FrameReport&)>& on_frame) {
    driver.probe();
    driver.load_program(cfg.job.levels);
    int skipped = 0, last_sequence = 0;
    for (int done = 0; done < cfg.frames;) {
        io.wait_for_interrupt(IRQ_CAMERA);
        const int sequence = int(io.read32(cfg.camera_base + camera_reg::SEQUENCE));
        OrbFrameJob job = cfg.job;
        job.frame_addr = io.read32(cfg.camera_base + camera_reg::BUFFER_ADDR);
        io.write32(cfg.camera_base + camera_reg::IRQ_ACK, 1);
        skipped += sequence - last_sequence - 1;  // frames that came while we were busy
        last_sequence = sequence;
        FrameReport rep;
        rep.index = sequence - 1;
        rep.start_s = io.now_seconds();
        rep.result = driver.process(job);
        rep.end_s = io.now_seconds();
        if (rep.result.ok()) {
            rep.tracking = frontend.track(rep.result.features);
            io.compute(std::uint64_t(cfg.frontend_cost.cycles_per_feature * double(rep.tracking.features) +
                                     cfg.frontend_cost.cycles_per_distance * double(rep.tracking.distances)));
        }
        rep.tracked_s = io.now_seconds();
        on_frame(rep);
        done = rep.index + 1;
    }
    return skipped;
}

}  // namespace orbvp::sw
