// cpu.model=iss: the run's ARM task is a firmware ELF on cpu0's instruction-set simulator
// (platform/soc/iss). The firmware gets the scenario's standard job through the core port and
// hands every processed frame back through it; its console goes to OUTDIR/console.log.
#pragma once
#include <string>

#include "platform/run/scenario_run.hpp"

namespace orbvp {

// cpu.firmware, or the bundled build when it is empty.
std::string firmware_path(const SocConfig& cfg);
// Before simulating: the firmware is a loadable ARM ELF and the rest of the configuration is
// one the ISS runs. Throws ParamError naming the key.
void check_firmware_run(const ParamSet& p, const SocConfig& cfg);
// Before simulating, with extractor.engine=arm: frames of width x height fit the core's local
// RAM beside the firmware (it holds the frame and each level twice: the level, its smoothing).
// Throws std::invalid_argument saying why not.
void check_firmware_frame(const SocConfig& cfg, int width, int height);
// Runs the firmware on t.io's core until it exits; throws on a fault or a failed firmware.
void run_firmware(TaskContext& t);

}  // namespace orbvp
