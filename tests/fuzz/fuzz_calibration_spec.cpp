// Fuzz target: a calibration spec (scenario, fit, measurements), checked against its scenario's
// parameters as orbvp calibrate does before any run. As for sweep specs, the seeds name the
// bundled default scenario as /proc/self/cwd/scenarios/default.yaml. Refusals are
// ParamError/InputError; anything else escaping, or a memory error, is a bug.
#include <cstddef>
#include <cstdint>

#include "platform/calibrate/calibration_spec.hpp"
#include "platform/host/input_error.hpp"
#include "tests/fuzz/memory_file.hpp"
#include "tlm/config/param_set.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const orbvp::fuzz::MemoryFile file(data, size);
    try {
        (void)orbvp::load_calibration_spec(file.path());
    } catch (const orbvp::BadInput&) {  // a documented refusal
    }
    return 0;
}
