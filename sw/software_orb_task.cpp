#include "sw/software_orb_task.hpp"

#include <vector>

#include "modules/control_unit/register_map.hpp"

namespace orbvp::sw {

int run_software_extraction_task(BusIo& io, const SoftwareExtraction& extract, SlamFrontend& frontend,
                                 const FrameTaskConfig& cfg, const std::function<void(const FrameReport&)>& on_frame) {
    CameraDriver camera(io, cfg.camera_base);
    GrayImage frame;
    frame.width = cfg.job.width;
    frame.height = cfg.job.height;
    for (int done = 0; done < cfg.frames;) {
        const CameraFrame cam = camera.next();
        FrameReport rep;
        rep.index = cam.index;
        rep.start_s = io.now_seconds();
        frame.pixels.resize(std::size_t(frame.width) * frame.height);
        io.read_block(cam.buffer_addr, frame.pixels.data(), frame.pixels.size());
        const ExtractResult r = extract(frame);
        rep.result.status = reg::STATUS_DONE;  // the software's own result
        for (const LevelResult& l : r.levels) {
            rep.result.features_per_level.push_back(int(l.features.size()));
            rep.result.dropped_per_level.push_back(l.dropped);
            rep.result.features.insert(rep.result.features.end(), l.features.begin(), l.features.end());
        }
        rep.result.interrupt_s = rep.end_s = io.now_seconds();
        rep.software_s = rep.end_s - rep.start_s;
        rep.tracking = frontend.track(rep.result.features);
        io.compute(std::uint64_t(cfg.frontend_cost.cycles_per_feature * double(rep.tracking.features) +
                                 cfg.frontend_cost.cycles_per_distance * double(rep.tracking.distances)));
        rep.tracked_s = io.now_seconds();
        on_frame(rep);
        done = rep.index + 1;
    }
    return camera.skipped();
}

}  // namespace orbvp::sw
