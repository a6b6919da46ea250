#include "platform/run/run_folder_report.hpp"

#include <filesystem>

#include "platform/host/input_error.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/run/point_runner.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {

nlohmann::json load_run_report(const std::string& outdir) {
    const std::string path = outdir + "/report.json";
    std::error_code ec;
    if (std::filesystem::is_directory(outdir, ec)) {
        const auto marker = read_output_marker(outdir);
        if (marker && marker->written_by != "orbvp run" && marker->written_by != "orbvp")
            throw InputError(outdir + ": written by `" + marker->written_by +
                             "`, expected the output folder of `orbvp run`");
    }
    std::string text;
    try {
        text = read_input_file(path, "file", kMaxReportBytes);
    } catch (const FileError& e) {
        throw InputError(std::string(e.what()) + " (is " + outdir + " the output folder of `orbvp run`?)");
    }
    nlohmann::json report;
    try {
        report = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(path + ": not JSON: " + e.what());
    }
    if (!report.is_object()) throw InputError(path + ": expected a JSON object (the report of `orbvp run`)");
    return report;
}

const nlohmann::json& report_field(const nlohmann::json& j, const std::string& key, const std::string& where) {
    if (!j.is_object() || !j.contains(key)) throw InputError(where + "." + key + ": missing");
    return j[key];
}

double report_number(const nlohmann::json& j, const std::string& key, const std::string& where) {
    const nlohmann::json& v = report_field(j, key, where);
    if (!v.is_number()) throw InputError(where + "." + key + ": expected a number, got " + v.dump().substr(0, 40));
    return v.get<double>();
}

}  // namespace orbvp
