// Fuzz target: `--set key=value` on the parameter set of orbvp run, then the configuration the
// SoC is built from. The input's first line is one assignment; the rest more of them, so
// interactions between parameters get exercised too. Refusals are ParamError; anything else
// escaping, or a memory error, is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "platform/soc/soc_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    orbvp::ParamSet params;
    orbvp::SocConfig::declare(params);
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        for (std::string line; std::getline(in, line);) params.set_assignment(line);
        (void)orbvp::SocConfig::from(params);
    } catch (const orbvp::ParamError&) {
    }
    return 0;
}
