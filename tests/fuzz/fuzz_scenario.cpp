// Fuzz target: the scenario parser with every key orbvp run knows. Any input either loads or is
// refused with ParamError/InputError (the file:line: key messages); anything else escaping, or
// a memory error, is a bug.
#include <cstddef>
#include <cstdint>

#include "platform/config/scenario.hpp"
#include "platform/host/input_error.hpp"
#include "platform/soc/soc_config.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const orbvp::fuzz::MemoryFile file(data, size);
    try {
        const orbvp::Scenario s = orbvp::load_scenario(file.path(), {}, &orbvp::SocConfig::declare);
        (void)orbvp::SocConfig::from(s.params);
    } catch (const orbvp::BadInput&) {  // a documented refusal
    }
    return 0;
}
