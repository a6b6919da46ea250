// The frame task of ORB in software (the paper's Table II baselines): the core takes each
// camera frame from DDR, extracts its features itself and hands them to the SLAM front end.
// No parameter code: the ARM firmware of extractor.engine=arm (sw/firmware) runs it too, with
// the kernels as machine code, where the platform's task model runs the reference model.
#pragma once
#include <functional>

#include "modules/feature_extractor/extract_result.hpp"
#include "sw/frame_task.hpp"

namespace orbvp::sw {

// One frame's features, computed by the core (and its time spent, on a model that declares it).
using SoftwareExtraction = std::function<ExtractResult(const GrayImage& frame)>;

// Like run_frame_task, with `extract` on the core instead of the accelerator.
int run_software_extraction_task(BusIo& io, const SoftwareExtraction& extract, SlamFrontend& frontend,
                                 const FrameTaskConfig& cfg, const std::function<void(const FrameReport&)>& on_frame);

}  // namespace orbvp::sw
