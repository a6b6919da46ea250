#define BOOST_TEST_MODULE test_energy_model
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/energy_model.hpp"

#include <string>

using namespace orbvp;
using sc_core::sc_time;

namespace {
const std::string tech_file = "tests/tlm/data/test_technology.yaml";  // tests run from the repo root
}

BOOST_AUTO_TEST_CASE(loads_the_technology_file) {
    const EnergyTable t = EnergyTable::load(tech_file);
    BOOST_TEST(t.technology() == "orbvp test technology (not a real process)");
    BOOST_TEST(t.block_names() == (std::vector<std::string>{"bus", "ddr"}), boost::test_tools::per_element());
    BOOST_TEST(t.block("ddr").static_mw == 100.0);
    BOOST_TEST(t.block("ddr").event_pj.at("write_bytes") == 12.5);
    BOOST_TEST(t.block("bus").event_pj.size() == 2u);
    BOOST_CHECK_THROW(t.block("gpu"), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(energy_is_counts_times_cost_plus_static_power_times_time) {
    const EnergyModel m(EnergyTable::load(tech_file));
    ActivityCounters c;
    c.add("reads", 3);
    c.add("read_bytes", 192);
    c.add("writes", 1);
    c.add("write_bytes", 64);
    c.add("transactions", 4);
    const Energy e = m.energy("ddr", c, sc_time(2, sc_core::SC_MS));
    // 3 x 1000 + 192 x 10 + 1 x 1200 + 64 x 12.5 + 4 x 0 = 6920 pJ
    BOOST_TEST(e.dynamic_pj == 6920.0);
    // 100 mW x 2 ms = 0.2 mJ = 2e8 pJ
    BOOST_TEST(e.static_pj == 2e8, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(e.total_pj() == 2e8 + 6920.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(per_frame_energy_from_snapshot_diff) {
    const EnergyModel m(EnergyTable::load(tech_file));
    ActivityCounters c;
    c.add("beats", 10);
    const ActivityCounters frame_start = c.snapshot();
    c.add("beats", 25);
    c.add("transactions", 5);
    const Energy e = m.energy("bus", c.diff(frame_start), sc_time(1, sc_core::SC_US));
    BOOST_TEST(e.dynamic_pj == 25 * 4.0 + 5 * 1.0);
    BOOST_TEST(e.static_pj == 2.5e3, boost::test_tools::tolerance(1e-12));  // 2.5 mW x 1 us
}

BOOST_AUTO_TEST_CASE(event_without_cost_is_an_error_not_zero) {
    const EnergyModel m(EnergyTable::load(tech_file));
    ActivityCounters c;
    c.add("beats", 1);
    c.add("retries", 0);  // even a zero count: the table must price every event the block counts
    try {
        m.energy("bus", c, sc_core::SC_ZERO_TIME);
        BOOST_FAIL("unpriced event accepted");
    } catch (const std::runtime_error& e) {
        BOOST_TEST(std::string(e.what()) ==
                   "energy model: block 'bus' counts event 'retries' (0 times) but " + tech_file +
                       " gives it no energy cost (blocks.bus.events.retries)");
    }
    BOOST_CHECK_THROW(m.energy("gpu", c, sc_core::SC_ZERO_TIME), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(bad_value_names_file_line_and_key) {
    try {
        EnergyTable::load("tests/tlm/data/bad_technology_value.yaml");
        BOOST_FAIL("bad value accepted");
    } catch (const TechnologyFileError& e) {
        BOOST_TEST(e.file() == "tests/tlm/data/bad_technology_value.yaml");
        BOOST_TEST(e.line() == 5);
        BOOST_TEST(e.key() == "blocks.ddr.events.reads");
        BOOST_TEST(std::string(e.what()) ==
                   "technology file tests/tlm/data/bad_technology_value.yaml:5: key 'blocks.ddr.events.reads': "
                   "expected a number");
    }
}

BOOST_AUTO_TEST_CASE(unknown_key_names_file_line_and_key) {
    try {
        EnergyTable::load("tests/tlm/data/bad_technology_key.yaml");
        BOOST_FAIL("unknown key accepted");
    } catch (const TechnologyFileError& e) {
        BOOST_TEST(e.line() == 4);
        BOOST_TEST(e.key() == "blocks.ddr.stattic_mw");
    }
}

BOOST_AUTO_TEST_CASE(other_malformed_files) {
    BOOST_CHECK_THROW(EnergyTable::load("tests/tlm/data/no_such_file.yaml"), TechnologyFileError);
    try {
        EnergyTable::parse("blocks:\n  ddr: [1, 2\n", "<inline>");
        BOOST_FAIL("syntax error accepted");
    } catch (const TechnologyFileError& e) {
        BOOST_TEST(e.file() == "<inline>");
        BOOST_TEST(e.line() > 0);
    }
    BOOST_CHECK_THROW(EnergyTable::parse("technology: x\n", "<inline>"), TechnologyFileError);  // no blocks
    BOOST_CHECK_THROW(EnergyTable::parse("blocks:\n  ddr:\n    static_mw: -1\n", "<inline>"), TechnologyFileError);
    BOOST_CHECK_THROW(EnergyTable::parse("blocks:\n  ddr:\n    events: 3\n", "<inline>"), TechnologyFileError);
    BOOST_CHECK_THROW(EnergyTable::parse("- a\n- b\n", "<inline>"), TechnologyFileError);
}

BOOST_AUTO_TEST_CASE(tables_built_in_code) {
    EnergyTable t;
    t.set_static_mw("resize", 1.0);
    t.set_event_pj("resize", "pixels", 0.5);
    const EnergyModel m(t);
    ActivityCounters c;
    c.add("pixels", 640 * 480);
    BOOST_TEST(m.energy("resize", c, sc_core::SC_ZERO_TIME).dynamic_pj == 153600.0);
}
