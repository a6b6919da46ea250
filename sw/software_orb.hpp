// ORB in software on the ARM core (the paper's Table II baselines): the core reads the camera's
// frame from DDR, the reference model computes the features (the same bits the accelerator
// gives), and a per-stage CPU cost model declares the core's time through BusIo::compute:
// instructions per pixel for the pyramid, FAST and the Gaussian, per feature for the moments,
// the orientation and the descriptor, divided by the instructions per cycle the core sustains.
#pragma once
#include <functional>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "sw/software_orb_task.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp::sw {

struct SoftwareOrbCost {
    double cpu_ipc;
    double pyramid_instructions_per_pixel, fast_instructions_per_pixel, gaussian_instructions_per_pixel;
    double moments_instructions_per_feature, orientation_instructions_per_feature, descriptor_instructions_per_feature;

    SoftwareOrbCost() { params().set_defaults(*this); }
    static const ParamTable<SoftwareOrbCost>& params();
    // CPU cycles of one frame's extraction.
    double cycles(const ExtractResult& r) const;
};

// run_software_extraction_task with the reference model `orb`, its time declared by `cost`.
int run_software_orb_task(BusIo& io, const OrbExtractor& orb, const SoftwareOrbCost& cost, SlamFrontend& frontend,
                          const FrameTaskConfig& cfg, const std::function<void(const FrameReport&)>& on_frame);

}  // namespace orbvp::sw
