// report.json and trace.csv of a run (docs/file-formats.md): summary, per-frame figures,
// per-module busy/stall/energy, resources, and every parameter in force.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/config/scenario.hpp"
#include "platform/power/power_model.hpp"
#include "platform/soc/fault_injector.hpp"
#include "platform/soc/soc.hpp"
#include "platform/trace/recorded_frame.hpp"
#include "tlm/technology.hpp"

namespace orbvp {

// report.json's schema_version (docs/report.schema.json): raised when a key is removed or
// renamed or changes its type, unit or meaning; added keys keep it.
inline constexpr int kReportSchemaVersion = 1;

struct RunFacts {
    const Scenario& scenario;
    const SocConfig& cfg;
    const Soc& soc;
    const std::vector<RecordedFrame>& frames;
    const Technology& tech;
    int skipped_frames;
    double wall_seconds;
    double decode_seconds;        // CPU time reading and decoding the frame files (the decoding thread's)
    double decode_wait_seconds;   // of wall_seconds: the simulation waiting for a frame to be decoded
    double output_write_seconds;  // writing outputs while the simulation ran (not in wall_seconds)
    FaultCounts faults_injected;
};

// report.json but its frames[] (platform/report/report_frames).
nlohmann::json run_report(const RunFacts& f);
std::string frame_trace_csv(const RunFacts& f);

}  // namespace orbvp
