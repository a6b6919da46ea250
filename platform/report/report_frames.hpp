// report.json's frames[] (docs/file-formats.md): one entry per frame the ARM task reported,
// written to a temporary file as the frames arrive, so that a long run does not hold them all
// as JSON until its end; write_report() puts them where nlohmann's dump(2) of the whole document
// puts them, byte for byte.
#pragma once
#include <cstddef>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "modules/control_unit/command_timeline.hpp"
#include "platform/power/power_model.hpp"
#include "platform/soc/soc_config.hpp"
#include "platform/trace/recorded_frame.hpp"

namespace orbvp {

class ReportFrames {
public:
    explicit ReportFrames(std::string scratch);  // the temporary file (removed by write_report and on destruction)
    ~ReportFrames();
    ReportFrames(const ReportFrames&) = delete;
    ReportFrames& operator=(const ReportFrames&) = delete;

    // The entry of `r`, the run's frame at `position`: its figures, energy (report.json's model)
    // and the Control Unit's commands (`timelines` is empty with extractor.engine=arm).
    void add(const RecordedFrame& r, std::size_t position, const std::vector<FrameTimeline>& timelines,
             const SocConfig& cfg, const PowerModel& power, const std::vector<std::string>& sources);
    std::size_t size() const { return count_; }
    // report.json at `path`: `report` (which has no "frames") with the entries as its frames[];
    // throws std::runtime_error naming a file that cannot be written.
    void write_report(const std::string& path, nlohmann::json report);

private:
    std::string scratch_;
    std::ofstream out_;
    std::size_t count_ = 0;
};

}  // namespace orbvp
