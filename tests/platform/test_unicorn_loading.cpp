// Unicorn is not linked into orbvp: a process maps the library only when it makes its first
// instruction-set simulator (cpu.model=iss), so every other run starts without loading it.
#define BOOST_TEST_MODULE test_unicorn_loading
#include "tlm/testing/sc_test_main.hpp"

#include <fstream>
#include <sstream>

#include "platform/soc/iss/unicorn_api.hpp"

namespace {
bool unicorn_mapped() {
    std::ifstream maps("/proc/self/maps");
    std::ostringstream s;
    s << maps.rdbuf();
    return s.str().find("libunicorn") != std::string::npos;
}
}  // namespace

BOOST_AUTO_TEST_CASE(loaded_on_first_use) {
    BOOST_TEST(!unicorn_mapped());
    const orbvp::UnicornApi& uc = orbvp::UnicornApi::get();
    BOOST_TEST(unicorn_mapped());
    uc_engine* engine = nullptr;
    BOOST_TEST(uc.open(UC_ARCH_ARM, UC_MODE_ARM, &engine) == UC_ERR_OK);
    BOOST_TEST(uc.close(engine) == UC_ERR_OK);
    BOOST_TEST(&orbvp::UnicornApi::get() == &uc);
}
