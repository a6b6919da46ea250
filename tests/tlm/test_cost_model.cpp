// The technology file (every coefficient with a source or a stated assumption, bad files
// refused with file:line:key) and the cost model that turns a block's declared structure into
// ALUTs, registers, DSP and M20K blocks and energies.
#define BOOST_TEST_MODULE test_cost_model
#include "tlm/testing/sc_test_main.hpp"

#include <fstream>
#include <regex>

#include "tlm/cost_model.hpp"
#include "tlm/memory_costs.hpp"

using namespace orbvp;

namespace {

const std::string kBundled = "scenarios/tech/stratix_v.yaml";  // tests run from the repository root

std::string bundled_text() {
    std::ifstream in(kBundled);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The bundled file with one line replaced (the first line containing `find`).
std::string with_line(const std::string& find, const std::string& replacement) {
    std::string t = bundled_text();
    const std::size_t at = t.find(find);
    BOOST_REQUIRE(at != std::string::npos);
    const std::size_t begin = t.rfind('\n', at) + 1, end = t.find('\n', at);
    return t.substr(0, begin) + replacement + t.substr(end);
}

int line_of(const std::string& text, const std::string& find) {
    const std::size_t at = text.find(find);
    return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
}

void expect_error(const std::string& text, const std::string& needle, int line = 0) {
    try {
        Technology::parse(text, "bad.yaml");
        BOOST_FAIL("accepted a bad technology file (" << needle << ")");
    } catch (const TechnologyFileError& e) {
        const std::string what = e.what();
        BOOST_TEST_INFO(what);
        BOOST_TEST(what.find(needle) != std::string::npos);
        if (line) BOOST_TEST(what.find("bad.yaml:" + std::to_string(line)) != std::string::npos);
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(bundled_file_gives_every_coefficient_a_provenance) {
    const Technology t = Technology::load(kBundled);
    BOOST_TEST(t("device.max_clock_hz") == 600e6);
    BOOST_TEST(t.list("m20k.widths").size() == 6u);
    const nlohmann::json j = t.to_json();
    BOOST_TEST(j.size() >= 30u);
    for (const auto& [key, v] : j.items()) {
        BOOST_TEST_INFO(key);
        BOOST_TEST((v.contains("source") != v.contains("assumption")));
        BOOST_TEST(!(v.contains("source") ? v["source"] : v["assumption"]).get<std::string>().empty());
    }
}

BOOST_AUTO_TEST_CASE(bad_technology_files_name_file_line_and_key) {
    const std::string clock = "  max_clock_hz:";
    expect_error(with_line(clock, "  max_clock_hz: {value: 600e6}"), "device.max_clock_hz': missing source",
                 line_of(bundled_text(), clock));
    expect_error(with_line(clock, "  max_clock_hz: {value: -1, source: x}"), "cannot be negative",
                 line_of(bundled_text(), clock));
    expect_error(with_line(clock, "  max_clock_hz: {value: 600e6, source: x, assumption: y}"), "not both");
    expect_error(with_line(clock, "  max_clock_hz: {value: 600e6, sorce: x}"),
                 "device.max_clock_hz.sorce': unknown field");
    expect_error(with_line(clock, "  max_clock_hz: {value: 600e6, source: x}\n  max_clok_hz: {value: 1, source: x}"),
                 "device.max_clok_hz': unknown key", line_of(bundled_text(), clock) + 1);
    expect_error(with_line(clock, ""), "device.max_clock_hz': missing");
    expect_error(with_line("  widths:", "  widths: {value: 40, source: x}"), "expected a list of numbers");
    expect_error("device: [1, 2\n", "YAML syntax error");
    BOOST_CHECK_THROW(Technology::load("tests/tlm/no_such_technology.yaml"), TechnologyFileError);
}

BOOST_AUTO_TEST_CASE(m20k_mapping_picks_the_fewest_blocks_over_the_width_modes) {
    const Technology t = Technology::load(kBundled);
    const CostModel m(t);
    // LB1: 31 lines of 8 bits (248 bits) x 640 columns: 13 blocks in 1Kx20 (14 in 512x40).
    const M20kMapping lb1 = m.m20k({"lb1", 248, 640});
    BOOST_TEST(lb1.blocks == 13);
    BOOST_TEST(lb1.width_mode == 20);
    BOOST_TEST(lb1.per_access == 13);
    BOOST_TEST(m.m20k({"imem", 32, 256}).blocks == 1);   // 512x40
    BOOST_TEST(m.m20k({"deep", 1, 40000}).blocks == 3);  // 16Kx1 (parity bits only in the x5..x40 modes)
    const Resources r = m.resources(MemoryPart{"ram", 64, 4096});
    BOOST_TEST(r.bram_bytes == 32768.0);
    BOOST_TEST(r.m20k_bytes == r.m20k_blocks * 2560.0);
}

BOOST_AUTO_TEST_CASE(logic_resources_and_event_energy_follow_the_declared_structure) {
    const Technology t = Technology::load(kBundled);
    const CostModel m(t);
    HardwareCost c;
    c.block = "test";
    LogicPart& p = c.part("p");
    p.adder_bits = 100;
    p.mux_bits = 8;
    p.mux_inputs = 961;  // a 31x31 window to one byte: ceil(960 / 3) = 320 LUTs per bit
    p.lut_functions = 5;
    p.register_bits = 40;
    p.multipliers = {{9, 9}, {28, 18}};  // one block, then two partial products
    const Resources r = m.resources(p);
    BOOST_TEST(r.aluts == 100 + 8 * 320 + 5);
    BOOST_TEST(r.registers == 40);
    BOOST_TEST(r.dsps == 3);
    c.memories.push_back({"mem", 40, 512});
    c.events["op"] = {{{"p", 2}}, {{"mem", 3}}, {{"ddr.pj_per_byte", 1}}};
    const double part_pj = t("logic.toggle_rate") * (r.aluts * t("logic.alut_toggle_pj") + 40 * t("logic.register_"
                                                                                                  "toggle_pj")) +
                           3 * t("dsp.multiply_pj");
    const double mem_pj = t("m20k.access_pj") + 40 * t("m20k.bit_pj");
    BOOST_TEST(m.event_pj(c, "op") == 2 * part_pj + 3 * mem_pj + t("ddr.pj_per_byte"),
               boost::test_tools::tolerance(1e-12));
    BOOST_CHECK_THROW(m.event_pj(c, "undeclared"), std::runtime_error);  // an event without a cost is an error
    BOOST_TEST(m.clocked_pj_per_cycle(c) ==
                   40 * t("clock.register_pj") + 1 * t("clock.m20k_pj") + 3 * t("clock.dsp_pj"),
               boost::test_tools::tolerance(1e-12));
    // Static power by area: the whole device would take it all.
    Resources device;
    device.aluts = t("device.aluts");
    device.m20k_blocks = t("device.m20k_blocks");
    device.dsps = t("device.dsps");
    BOOST_TEST(m.static_share_w(device) == t("device.static_w"), boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(shared_memories_cost_per_port_word_and_ddr_per_byte) {
    const Technology t = Technology::load(kBundled);
    const CostModel m(t);
    const HardwareCost ram = onchip_ram_cost("ram2", 32768, 8);
    BOOST_TEST(m.resources(ram).m20k_blocks == 13);  // 64 bits x 4096: 2Kx10 would need 14, 512x40 16
    // A byte is an eighth of one 64-bit port access.
    const M20kMapping map = m.m20k(ram.memories.front());
    BOOST_TEST(m.event_pj(ram, "read_bytes") == (map.per_access * t("m20k.access_pj") + 64 * t("m20k.bit_pj")) / 8,
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(m.event_pj(ram, "reads") == 0.0);
    const HardwareCost ddr = ddr_cost();
    BOOST_TEST(m.event_pj(ddr, "read_bytes") == t("ddr.pj_per_byte") + t("io.pj_per_byte"));
}
