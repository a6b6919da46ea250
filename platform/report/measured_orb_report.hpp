// cpu.model=iss with extractor.engine=arm: what the ARM's ORB firmware measured, for report.json.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "platform/trace/recorded_frame.hpp"

namespace orbvp {

// frames[].cpu_stage_instructions: per level its pixels, features and each stage's instructions.
nlohmann::json measured_levels_json(const sw::FrameReport& r);
// summary.software_orb_measured: the sw_orb.* counts over the run's frames, each stage's
// instructions over its pixels (the pyramid's: those of levels 1 and up) or over the features,
// each under its parameter's name without the "sw_orb." prefix.
nlohmann::json measured_software_orb(const std::vector<RecordedFrame>& frames);

}  // namespace orbvp
