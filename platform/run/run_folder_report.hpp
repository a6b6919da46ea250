// The report.json of an `orbvp run` output folder, for the commands that read one back
// (`orbvp explain`, `orbvp diff`). What is not one is bad input (InputError, exit 2) whose
// message names the file and what was expected.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace orbvp {

// OUTDIR/report.json parsed: refused when OUTDIR is missing or was written by another command
// (its marker), or report.json is missing, unreadable or not a JSON object.
nlohmann::json load_run_report(const std::string& outdir);

// j[key], refused as "WHERE.KEY: missing" when j is not an object holding it.
const nlohmann::json& report_field(const nlohmann::json& j, const std::string& key, const std::string& where);
// j[key] as a number, refused as "WHERE.KEY: expected a number" otherwise.
double report_number(const nlohmann::json& j, const std::string& key, const std::string& where);

}  // namespace orbvp
