// What a run keeps of each frame the ARM task reported until it writes report.json, trace.csv
// and power.csv: the report without its features (features/frame_NNNN.csv is written when the
// frame arrives: a long run would otherwise hold every feature of every frame), how many there
// were, and the energy of what the blocks did for it.
#pragma once
#include <cstddef>

#include "sw/frame_task.hpp"

namespace orbvp {

struct RecordedFrame : sw::FrameReport {
    std::size_t features = 0;  // result.features.size() of the report (result.features is left empty)
    double event_pj = 0;       // PowerModel::event_pj of the blocks' activity since the frame before
    RecordedFrame(const sw::FrameReport& r, double event_pj)
        : sw::FrameReport(r), features(r.result.features.size()), event_pj(event_pj) {
        result.features = std::vector<Feature>();  // frees them ("= {}" would keep the capacity)
    }
};

}  // namespace orbvp
