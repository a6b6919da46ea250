// Fuzz target: a sweep spec, and the points it names when they are few (each point loads the
// scenario). The spec file lives in memory, so a scenario it names by a relative path is not
// there: the seeds name the bundled default as /proc/self/cwd/scenarios/default.yaml (the tests
// and .ci/sanitize run from the repository's root). Refusals are ParamError/InputError (the
// file:line: key messages); anything else escaping, or a memory error, is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "platform/host/input_error.hpp"
#include "platform/sweep/sweep_spec.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const orbvp::fuzz::MemoryFile file(data, size);
    try {
        const orbvp::SweepSpec s = orbvp::load_sweep_spec(file.path());
        double points = std::max(1, s.samples);
        for (const auto& axis : s.grid) points *= double(axis.second.size());
        if (points <= 16) (void)s.points();
    } catch (const orbvp::BadInput&) {  // a documented refusal
    }
    return 0;
}
