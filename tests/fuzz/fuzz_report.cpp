// Fuzz target: whatever reads a run's report.json back: `orbvp explain` and the sweep's figures
// of a point (read_run_report, read_figures). The input is the report; it is written to
// report.json in a scratch folder of this process. Refusals are exit code 2 (explain) or a point
// marked failed (sweep); anything escaping, or a memory or UB error, is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "platform/host/input_error.hpp"
#include "platform/run/explain_command.hpp"
#include "platform/run/point_runner.hpp"
#include "platform/sweep/sweep_results.hpp"

namespace {

struct Scratch {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("orbvp_fuzz_report_" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(dir); }
    ~Scratch() { std::filesystem::remove_all(dir); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Scratch scratch;
    std::ofstream(scratch.dir / "report.json", std::ios::binary)
        .write(reinterpret_cast<const char*>(data), std::streamsize(size));
    orbvp::PointRecord r;
    r.result.report = orbvp::read_run_report(scratch.dir.string());
    r.result.ok = !r.result.report.is_null();
    orbvp::read_figures(r);
    const int code = orbvp::run_explain({scratch.dir.string()});
    if (code != 0 && code != orbvp::kExitBadInput) __builtin_trap();
    return 0;
}
