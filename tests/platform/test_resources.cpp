// Resources from structure or from the blocks' Yosys tables (FAST, orientation, descriptor
// engine): every block derives ALUTs, registers, DSP and M20K blocks from what it contains, and
// they move the right way with the parameters. The paper's Table I (orientation unit at N = 21
// and N = 8) is a check of the model, not a fit.
#define BOOST_TEST_MODULE test_resources
#include "tlm/testing/sc_test_main.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "modules/descriptor/descriptor_cost.hpp"
#include "modules/feature_detection/feature_detection_cost.hpp"
#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/gaussian/gaussian_cost.hpp"
#include "modules/line_buffer/line_buffer_cost.hpp"
#include "modules/orientation/orientation_cost.hpp"
#include "platform/soc/soc_config.hpp"
#include "tlm/cost_model.hpp"
#include "tlm/memory_costs.hpp"

using namespace orbvp;

namespace {

const Technology& tech() {
    static const Technology t = Technology::load("scenarios/tech/stratix_v.yaml");
    return t;
}

AccelConfig config(const std::vector<std::string>& sets = {}) {
    ParamSet p;
    SocConfig::declare(p);
    for (const auto& s : sets) p.set_assignment(s);
    return AccelConfig::from(p);
}

Resources of(const HardwareCost& c) { return CostModel(tech()).resources(c); }

}  // namespace

namespace {

// A block's committed Yosys table: its rows as numbers, the header checked.
std::vector<std::vector<double>> yosys_table(const std::string& path, const std::string& header) {
    std::ifstream csv(path);
    std::string line;
    BOOST_TEST_REQUIRE(bool(std::getline(csv, line)), path << ": cannot read");
    BOOST_TEST_REQUIRE(line == header);
    std::vector<std::vector<double>> rows;
    while (std::getline(csv, line)) {
        std::vector<double> row;
        std::istringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
        BOOST_TEST_REQUIRE(row.size() == std::size_t(std::count(header.begin(), header.end(), ',') + 1));
        rows.push_back(row);
    }
    return rows;
}

}  // namespace

// The orientation unit's ALUTs and registers come from its RTL's Yosys table, one per
// orientation.rtl_style (modules/orientation/rtl/synth_results*.csv), through the model's
// least-squares fit: within 2 % of every synthesized point, and between them the fitted quadratic.
BOOST_AUTO_TEST_CASE(orientation_unit_resources_are_the_yosys_table) {
    const struct {
        const char* style;
        const char* table;
        OrientationStyle id;
        std::size_t points;
    } styles[] = {{"pipelined", "synth_results.csv", OrientationStyle::Pipelined, 18 + 16},  // N = 4..21, F grid
                  {"iterative", "synth_results_iterative.csv", OrientationStyle::Iterative, 4 + 6},
                  {"folded", "synth_results_folded.csv", OrientationStyle::Folded, 4 + 6}};
    for (const auto& st : styles) {
        const auto table =
            yosys_table(std::string("modules/orientation/rtl/") + st.table, "N,F,aluts,registers,dsps,memory_bits");
        BOOST_TEST_REQUIRE(table.size() >= st.points);
        for (const auto& row : table) {
            BOOST_TEST_CONTEXT(st.style << ", N = " << row[0] << ", F = " << row[1]) {
                const Resources r =
                    of(orientation_cost(config({std::string("orientation.rtl_style=") + st.style,
                                                "orientation.word_length=" + std::to_string(int(row[0])),
                                                "orientation.frac_bits=" + std::to_string(int(row[1]))})));
                BOOST_TEST(r.aluts == row[2], boost::test_tools::tolerance(0.02));
                BOOST_TEST(r.registers == row[3], boost::test_tools::tolerance(0.02));
                BOOST_TEST(r.dsps == row[4]);  // the two multipliers, as the technology file maps them
            }
        }
        BOOST_TEST(orientation_synth_fit(st.id).max_relative_residual() < 0.02, st.style);
    }
}

BOOST_AUTO_TEST_CASE(table_one_orientation_unit_is_a_check) {
    // Table I: N = 21: 2416 ALUTs, 3114 registers, 3 DSPs; N = 8: 848, 576, 3. A validation of
    // the model (which comes from Yosys), never its input.
    const Resources n21 = of(orientation_cost(config({"orientation.word_length=21"})));
    const Resources n8 = of(orientation_cost(config({"orientation.word_length=8"})));
    std::printf(
        "Table I check: N=21 %.0f ALUTs %.0f registers %.0f DSPs (paper 2416 / 3114 / 3); "
        "N=8 %.0f / %.0f / %.0f (paper 848 / 576 / 3)\n",
        n21.aluts, n21.registers, n21.dsps, n8.aluts, n8.registers, n8.dsps);
    // The unit shrinks with N as Table I does, by less: its sin/cos keep
    // orientation.frac_bits = 14 fraction bits whatever N is.
    BOOST_TEST(n21.aluts > n8.aluts);
    BOOST_TEST(n21.registers > n8.registers);
    BOOST_TEST(n8.aluts / n21.aluts > 848.0 / 2416);
    BOOST_TEST(n8.dsps == 2.0);  // the paper's two multipliers; Table I's third DSP is not in its stated structure
}

BOOST_AUTO_TEST_CASE(descriptor_engine_resources_are_the_yosys_table) {
    const auto table = yosys_table("modules/descriptor/rtl/synth_results.csv",
                                   "T,F,H,aluts,registers,dsps,memory_"
                                   "bits");
    bool has_32 = false;
    for (const auto& row : table) {
        BOOST_TEST_CONTEXT("T = " << row[0] << ", F = " << row[1] << ", H = " << row[2]) {
            has_32 = has_32 || row[0] == 32;
            const SynthResult fit = descriptor_synth_fit().at({int(row[0]), int(row[1]), int(row[2])});
            BOOST_TEST(fit.aluts == row[3], boost::test_tools::tolerance(0.02));
            BOOST_TEST(fit.registers == row[4], boost::test_tools::tolerance(0.02));
            BOOST_TEST(row[5] == 0);  // the products are logic (-nodsp)
        }
    }
    BOOST_TEST(has_32);  // the paper's 32 tests a cycle is a synthesized point
    // The model's engines are the fit at the configured point, once per engine.
    const HardwareCost d = descriptor_cost(config({"descriptor.pattern_region=disc", "descriptor.engines=2"}));
    const Resources engines = CostModel(tech()).resources(*d.find_part("engines"));
    BOOST_TEST(engines.aluts == 2 * descriptor_synth_fit().at({8, 14, 15}).aluts);
    BOOST_TEST(engines.registers == 2 * descriptor_synth_fit().at({8, 14, 15}).registers);
    BOOST_TEST(engines.dsps == 0.0);
}

BOOST_AUTO_TEST_CASE(descriptor_resources_follow_parallelism_and_pattern_region) {
    const Resources p8 = of(descriptor_cost(config()));
    const Resources p1 = of(descriptor_cost(config({"descriptor.tests_per_cycle=1"})));
    const Resources p16 = of(descriptor_cost(config({"descriptor.tests_per_cycle=16"})));
    BOOST_TEST(p1.aluts < p8.aluts);
    BOOST_TEST(p8.aluts < p16.aluts);
    const Resources disc = of(descriptor_cost(config({"descriptor.pattern_region=disc"})));
    BOOST_TEST(disc.aluts < p8.aluts);  // 961:1 read multiplexers instead of 2025:1
    const Resources lb3_disc = of(line_buffer_cost("lb3", 31, 640)), lb3_square = of(line_buffer_cost("lb3", 45, 640));
    BOOST_TEST(lb3_disc.registers < lb3_square.registers);      // RB3 31x31 instead of 43x43
    BOOST_TEST(lb3_disc.m20k_blocks < lb3_square.m20k_blocks);  // LB3 31 lines instead of 45
    BOOST_TEST(lb3_disc.registers >= 31 * 31 * 8);
    // whole_image: RB3 is the descriptor's own, loaded from the RAM.
    const Resources whole =
        of(descriptor_cost(config({"descriptor.pattern_region=disc", "descriptor.buffering=whole_image"})));
    BOOST_TEST(whole.registers == disc.registers + 31 * 31 * 8, boost::test_tools::tolerance(1e-9));
    // Read ports beyond the lanes' own are idle multiplexers: more ALUTs, the same engines.
    const HardwareCost spare =
        descriptor_cost(config({"descriptor.pattern_region=disc", "descriptor.rb3_read_ports=20"}));
    BOOST_TEST_REQUIRE(spare.find_part("spare_read_ports"));
    BOOST_TEST(of(spare).aluts > disc.aluts);
}

BOOST_AUTO_TEST_CASE(line_buffers_follow_the_frame_width) {
    const Resources vga = of(feature_detection_cost(config()));
    const Resources hd = of(feature_detection_cost(config({"frame.max_width=1280", "frame.max_height=720"})));
    BOOST_TEST(hd.m20k_blocks > vga.m20k_blocks);
    BOOST_TEST(hd.aluts == vga.aluts);  // the logic does not depend on the width
    BOOST_TEST(of(line_buffer_cost("lb2", 7, 1280)).m20k_blocks > of(line_buffer_cost("lb2", 7, 640)).m20k_blocks);
    BOOST_TEST(of(gaussian_cost(config({"frame.max_width=1280"}))).aluts == of(gaussian_cost(config())).aluts);
    // RAM1 holds every level: more levels, more blocks.
    const AccelConfig two = config(), three = config({"pyramid.levels=3"});
    BOOST_TEST(of(onchip_ram_cost("ram1", three.ram1_bytes(), 8)).m20k_blocks >
               of(onchip_ram_cost("ram1", two.ram1_bytes(), 8)).m20k_blocks);
}

BOOST_AUTO_TEST_CASE(slower_moments_unit_trades_adders_for_a_multiplexer) {
    const Resources one = of(feature_detection_cost(config()));
    const Resources eight = of(feature_detection_cost(config({"moments.cycles_per_feature=8"})));
    BOOST_TEST(eight.aluts < one.aluts);
    BOOST_TEST(eight.registers < one.registers);
}

// The moments unit's ALUTs and registers are its RTL's Yosys table at each folding factor
// (modules/feature_detection/rtl/synth_results_moments.csv): the row itself at every synthesized
// folding factor, between them linear in C.
BOOST_AUTO_TEST_CASE(moments_unit_resources_are_the_yosys_table) {
    const auto table =
        yosys_table("modules/feature_detection/rtl/synth_results_moments.csv", "C,aluts,registers,dsps,memory_bits");
    BOOST_TEST_REQUIRE(table.size() >= 4u);
    for (const auto& row : table) {
        BOOST_TEST_CONTEXT("moments.cycles_per_feature = " << row[0]) {
            const HardwareCost fd =
                feature_detection_cost(config({"moments.cycles_per_feature=" + std::to_string(int(row[0]))}));
            const LogicPart* m = fd.find_part("moments");
            BOOST_TEST_REQUIRE(m);
            const Resources r = CostModel(tech()).resources(*m);
            BOOST_TEST(r.aluts == row[1]);
            BOOST_TEST(r.registers == row[2]);
            BOOST_TEST(r.dsps == 0);
            BOOST_TEST(row[3] == 0);  // the weights and the slice index's product are logic
        }
    }
    const SynthResult three = moments_synth_point(3);  // halfway between C = 2 and 4
    BOOST_TEST(three.aluts == std::round((table[1][1] + table[2][1]) / 2));
    // The structure the fit reads: 31 lines of 749 pixels unfolded, ceil(31 / C) slots folded.
    BOOST_TEST(moments_shape(1).slots == 31);
    BOOST_TEST(moments_shape(1).leaves == disc_pixel_count());
    BOOST_TEST(moments_shape(16).slots == 2);
    BOOST_TEST(moments_shape(16).leaves == 2 * 31);
}

BOOST_AUTO_TEST_CASE(clocked_energy_per_cycle_is_the_clock_load) {
    const CostModel m(tech());
    const HardwareCost d = descriptor_cost(config());
    const Resources r = m.resources(d);
    BOOST_TEST(m.clocked_pj_per_cycle(d) == r.registers * tech()("clock.register_pj") +
                                                r.m20k_blocks * tech()("clock.m20k_pj") +
                                                r.dsps * tech()("clock.dsp_pj"),
               boost::test_tools::tolerance(1e-12));
}

// The FAST unit's ALUTs and registers are its RTL's as Yosys counted them: the committed table's
// row (modules/feature_detection/rtl/synth_results.csv), not a structural estimate.
BOOST_AUTO_TEST_CASE(fast_unit_resources_are_the_yosys_table) {
    const auto table =
        yosys_table("modules/feature_detection/rtl/synth_results.csv", "MAXW,XW,aluts,registers,dsps,memory_bits");
    BOOST_TEST_REQUIRE(table.size() == 1u);
    const double aluts = table[0][2], registers = table[0][3];
    const HardwareCost fd = feature_detection_cost(config());
    const LogicPart* fast = fd.find_part("fast_unit");
    BOOST_TEST_REQUIRE(fast);
    const Resources r = CostModel(tech()).resources(*fast);
    BOOST_TEST(r.aluts == aluts);
    BOOST_TEST(r.registers == registers);
    BOOST_TEST(aluts > 1000);  // a real synthesis, not a placeholder
    // Two pixels a clock take two units.
    const HardwareCost two = feature_detection_cost(config({"pipeline.pixels_per_clock=2"}));
    BOOST_TEST(CostModel(tech()).resources(*two.find_part("fast_unit")).aluts == 2 * aluts);
}
