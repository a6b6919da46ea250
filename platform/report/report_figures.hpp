// The numbers of report.json by name, as sweep objectives and `require` terms name them: a short
// name is a number of `summary` or else of `resources.total` (latency_ms, peak_power_w,
// m20k_blocks); a dotted path names any number of the report (memory.ddr_row_conflicts,
// modules.dma.stall_cycles, summary.energy_breakdown_mj.full_rate.device_static). Which names
// exist is read from report.json's schema (docs/report.schema.json, compiled in), so a spec
// naming a figure no report has is refused before anything runs.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace orbvp {

// "" when `name` is a numeric figure of the schema; otherwise why not, with close names.
std::string report_figure_problem(const std::string& name);

// The figure in `report`; throws std::out_of_range naming it when the report lacks it (a block
// this configuration does not have) or it is not a number.
double report_figure(const nlohmann::json& report, const std::string& name);

// Every figure the schema names outright: the short names, then the dotted paths (a block's or
// a cause's figures appear with '*' for the name).
const std::vector<std::string>& report_figure_names();

// report.json's JSON Schema, as docs/report.schema.json holds it.
const nlohmann::json& report_schema();

}  // namespace orbvp
