// Fuzz target: a `--params` file (parameters: {key: value}) over the parameters of orbvp run,
// then the configuration the SoC is built from. Refusals are ParamError; anything else
// escaping, or a memory error, is a bug.
#include <cstddef>
#include <cstdint>

#include "platform/config/scenario.hpp"
#include "platform/soc/soc_config.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const orbvp::fuzz::MemoryFile file(data, size);
    orbvp::ParamSet params;
    orbvp::SocConfig::declare(params);
    try {
        orbvp::apply_overlay(params, file.path());
        (void)orbvp::SocConfig::from(params);
    } catch (const orbvp::ParamError&) {
    }
    return 0;
}
