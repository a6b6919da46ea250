// timeline.png: a Gantt chart of one frame (the run's first accelerator frame), for people who
// would rather look than read: the Control Unit's commands on one row, below it each block's
// busy time coloured by the command it worked for, the DMA's and cpu0's bus transactions, and
// the ARM task's phases. Drawn by gnuplot from a script with the data inline.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "modules/control_unit/command_timeline.hpp"
#include "platform/trace/recorded_frame.hpp"
#include "platform/trace/trace_recorder.hpp"

namespace orbvp {

// The gnuplot script drawing frame `frame` (a position in `frames`, whose records `rec` still
// holds) into `png_name`, a fixed name in gnuplot's folder (GnuplotSession::file); nothing when that frame did not run on the accelerator (ORB in software).
std::optional<std::string> timeline_gnuplot_script(const std::vector<RecordedFrame>& frames,
                                                   const std::vector<FrameTimeline>& timelines,
                                                   const TraceRecorder& rec, std::size_t frame,
                                                   const std::string& png_name);

}  // namespace orbvp
