// A scenario file (YAML): which frames, and any parameter. Format:
//   name: default                       # optional
//   description: ...                    # optional
//   frames:
//     folder: frames/tum_fr3_office     # .png/.jpg files in name order; relative to this file
//     files: [a.png, b.png]             # ... or a list (one of folder/files)
//     count: 8                          # optional: the first N
//     repeat: 200                       # optional: cycle the frames to N (long runs)
//     resize: 1280x720                  # optional: every frame resized to WxH (bilinear)
//   parameters:                         # any parameter key (orbvp params lists them)
//     camera.fps: 30
//     fast.threshold: 20
//     ddr.controller_ns: {value: 20, range: {low: 10, high: 40}}   # its plausible range too
// Errors name the file, the line and the key.
#pragma once
#include <string>
#include <vector>

#include "tlm/config/param_set.hpp"

namespace orbvp {

struct Scenario {
    std::string path, name;
    std::vector<std::string> frames;          // image files, in order (repeats cycled in)
    int resize_width = 0, resize_height = 0;  // frames.resize, 0 = as the files are
    ParamSet params;                          // declared, scenario values applied, then --set
};

// `declare` adds every key a run knows; the scenario's values, then each parameter file of
// `overlays` in order, then `sets`. Throws ParamError with file:line: key on any problem.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets, void (*declare)(ParamSet&),
                       const std::vector<std::string>& overlays = {});
// The scenario's own keys (not parameters) that --set also takes: name, description, frames.folder,
// frames.files (a comma-separated list), frames.count, frames.repeat, frames.resize. Frame paths
// given so are relative to the current folder, as --set's file parameters are; frames.folder and
// frames.files replace the file's frames and its count.
const std::vector<std::string>& scenario_keys();

// A parameter file (`--params FILE`, what `orbvp calibrate` writes as calibrated.yaml):
//   parameters:
//     pipeline.pixels_per_clock: 0.25
void apply_overlay(ParamSet& params, const std::string& path);

}  // namespace orbvp
