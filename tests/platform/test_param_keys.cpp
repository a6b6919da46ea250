// Each parameter is declared once: its key is written as a string literal exactly once in the
// product's sources (modules/, platform/, tlm/, sw/), the line of its struct's parameter table;
// everything else reaches it through that line (key_of). Every parameter has its reasoning.
#define BOOST_TEST_MODULE test_param_keys
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "platform/soc/soc_config.hpp"

namespace fs = std::filesystem;
using namespace orbvp;

namespace {

ParamSet all_parameters() {
    ParamSet p;
    SocConfig::declare(p);
    return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_key_is_written_once_in_the_sources) {
    const ParamSet p = all_parameters();
    BOOST_TEST_REQUIRE(p.specs().size() > 80u);
    std::map<std::string, std::vector<std::string>> found;
    for (const auto& s : p.specs()) found[s.key];
    int files = 0;
    for (const char* root : {"modules", "platform", "tlm", "sw"})
        for (const auto& e : fs::recursive_directory_iterator(root)) {
            const std::string ext = e.path().extension().string();
            if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
            ++files;
            std::ifstream in(e.path());
            std::ostringstream text;
            text << in.rdbuf();
            const std::string t = text.str();
            for (auto& [key, where] : found)
                for (auto at = t.find('"' + key + '"'); at != std::string::npos; at = t.find('"' + key + '"', at + 1))
                    where.push_back(e.path().string());
        }
    BOOST_TEST_REQUIRE(files > 100);
    for (const auto& [key, where] : found) {
        std::string list;
        for (const auto& w : where) list += " " + w;
        BOOST_TEST(where.size() == 1u, key << " is written " << where.size() << " times:" << list);
    }
}

BOOST_AUTO_TEST_CASE(every_parameter_says_why_and_defaults_to_its_declared_value) {
    const ParamSet p = all_parameters();
    for (const auto& s : p.specs()) {
        BOOST_TEST(!s.doc.empty(), s.key);
        BOOST_TEST(s.origin == "default", s.key);
    }
    // A default-constructed configuration holds the declared defaults: the same run as from a
    // parameter set left at its defaults.
    const SocConfig defaults, read = SocConfig::from(p);
    BOOST_TEST(defaults.accel.clock_hz == read.accel.clock_hz);
    BOOST_TEST(defaults.accel.orb.pyramid_levels == read.accel.orb.pyramid_levels);
    BOOST_TEST(defaults.accel.dma.burst_bytes == read.accel.dma.burst_bytes);
    BOOST_TEST(defaults.ddr.t_rcd_ns == read.ddr.t_rcd_ns);
    BOOST_TEST(defaults.sw.sw_orb.descriptor_instructions_per_feature ==
               read.sw.sw_orb.descriptor_instructions_per_feature);
    BOOST_TEST(defaults.sw.cpu_core == read.sw.cpu_core);
    BOOST_TEST(defaults.fault.irq_drop_frame == -1);
    BOOST_TEST(key_of(&SocConfig::camera_fps) == "camera.fps");
    BOOST_TEST(key_of(&DmaParams::outstanding) == "dma.outstanding");
}
