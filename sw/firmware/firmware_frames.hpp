// What the bundled firmwares share: the frame task's configuration and the front end from the
// port's job, each processed frame handed back through REPORT, and the end of the run (EXIT
// with the frames skipped, or the failure with its reason on the console).
#pragma once
#include <functional>

#include "platform/soc/iss/port_map.hpp"
#include "sw/frame_task.hpp"

namespace orbvp::fw {

sw::FrameTaskConfig task_config(const port::FirmwareJob& job);
sw::SlamFrontend frontend(const port::FirmwareJob& job);
// `stages`: extractor.engine=arm, the frame's instructions per level and stage.
void send_report(const sw::FrameReport& r, const port::FirmwareOrbStages* stages = nullptr);
// Runs `task`, which returns the frames the camera delivered that it skipped, and ends the firmware.
[[noreturn]] void run_and_exit(const std::function<int()>& task);

}  // namespace orbvp::fw
