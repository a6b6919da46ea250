// The committed Yosys tables against a fresh synthesis (the synth_* fixtures run the synth
// targets into build/synth): the orientation unit at N = 8 and N = 21, the moments unit at C = 16,
// the descriptor engine at T = 1 (hierarchical: one lane and the shared part). And the tables' own structure: every
// word length 4..21, the two multipliers as the orientation unit's only DSP blocks, registers
// growing with N as a pipeline's do; the descriptor engine linear in its lanes.
#define BOOST_TEST_MODULE rtl_synth
#include <boost/test/unit_test.hpp>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

// A committed table's rows by their parameter columns (the first `params` columns).
struct Table {
    std::vector<std::string> columns;
    std::map<std::vector<long>, std::map<std::string, long>> rows;
};

Table committed_table(const std::string& path, std::size_t params) {
    std::ifstream in(path);
    BOOST_TEST_REQUIRE(bool(in), path << ": cannot read");
    Table t;
    std::string line, cell;
    std::getline(in, line);
    for (std::istringstream s(line); std::getline(s, cell, ',');) t.columns.push_back(cell);
    BOOST_TEST_REQUIRE(t.columns.size() == params + 4);
    while (std::getline(in, line)) {
        std::vector<long> key;
        std::map<std::string, long> row;
        std::istringstream s(line);
        for (std::size_t i = 0; i < t.columns.size(); ++i) {
            BOOST_TEST_REQUIRE(bool(std::getline(s, cell, ',')), path << ": short row '" << line << "'");
            row[t.columns[i]] = std::stol(cell);
            if (i < params) key.push_back(row[t.columns[i]]);
        }
        t.rows[key] = row;
    }
    return t;
}

Table orientation_table(const std::string& suffix = "") {
    return committed_table("modules/orientation/rtl/synth_results" + suffix + ".csv", 2);
}
Table descriptor_table() { return committed_table("modules/descriptor/rtl/synth_results.csv", 3); }

nlohmann::json fresh(const std::string& name) {
    const std::string path = std::string(ORBVP_SYNTH_DIR) + "/" + name + ".json";
    std::ifstream in(path);
    BOOST_TEST_REQUIRE(bool(in), path << ": missing (the synth_" << name << " test builds it)");
    return nlohmann::json::parse(in);
}

void check_equal(const nlohmann::json& j, const std::map<std::string, long>& row) {
    for (const char* r : {"aluts", "registers", "dsps", "memory_bits"}) BOOST_TEST(j[r].get<long>() == row.at(r), r);
}

}  // namespace

BOOST_AUTO_TEST_CASE(committed_tables_equal_a_fresh_synthesis) {
    const Table orientation = orientation_table();
    for (long n : {8L, 21L}) {
        BOOST_TEST_CONTEXT("orientation N = " << n << " (regenerate: cmake --build build --target synth_table)") {
            const nlohmann::json j = fresh("orientation_n" + std::to_string(n));
            BOOST_TEST(j["parameters"]["N"].get<long>() == n);
            check_equal(j, orientation.rows.at({n, 14}));
        }
    }
    for (const char* style : {"iterative", "folded"}) {
        BOOST_TEST_CONTEXT("orientation " << style << " N = 8 (regenerate: cmake --build build --target synth_table)") {
            const nlohmann::json j = fresh(std::string("orientation_") + style + "_n8");
            BOOST_TEST(j["parameters"]["N"].get<long>() == 8);
            check_equal(j, orientation_table(std::string("_") + style).rows.at({8, 14}));
        }
    }
    BOOST_TEST_CONTEXT("moments C = 16 (regenerate: cmake --build build --target synth_table)") {
        const nlohmann::json j = fresh("moments_c16");
        BOOST_TEST(j["parameters"]["C"].get<long>() == 16);
        check_equal(j, committed_table("modules/feature_detection/rtl/synth_results_moments.csv", 1).rows.at({16}));
    }
    BOOST_TEST_CONTEXT("descriptor T = 1 (regenerate: cmake --build build --target synth_table)") {
        const nlohmann::json j = fresh("descriptor_t1");
        BOOST_TEST(j["tool"].get<std::string>().find("-noflatten") != std::string::npos);
        check_equal(j, descriptor_table().rows.at({1, 14, 15}));
    }
}

BOOST_AUTO_TEST_CASE(orientation_table_covers_every_word_length_with_the_expected_structure) {
    const Table table = orientation_table();
    BOOST_TEST((table.columns == std::vector<std::string>{"N", "F", "aluts", "registers", "dsps", "memory_bits"}));
    for (long f : {6L, 10L, 14L, 17L, 20L}) {
        long prev_registers = 0, prev_aluts = 0, points = 0;
        for (long n = 4; n <= 21; ++n) {
            if (!table.rows.count({n, f})) continue;
            ++points;
            BOOST_TEST_CONTEXT("N = " << n << ", F = " << f) {
                const auto& r = table.rows.at({n, f});
                BOOST_TEST(r.at("dsps") == 2);  // the two multipliers; sqrt and dividers are ALM logic
                BOOST_TEST(r.at("memory_bits") == 0);
                BOOST_TEST(r.at("registers") > prev_registers);
                BOOST_TEST(r.at("aluts") > prev_aluts);
                prev_registers = r.at("registers");
                prev_aluts = r.at("aluts");
            }
        }
        BOOST_TEST(points == (f == 14 ? 18 : 4), "F = " << f);
    }
    // More fraction bits, a wider unit at every N.
    for (long n : {4L, 8L, 14L, 21L})
        BOOST_TEST(table.rows.at({n, 20}).at("aluts") > table.rows.at({n, 6}).at("aluts"), "N = " << n);
}

// The iterative units: one step of each operation, so their registers are the widths of one
// feature's state, far below the pipeline's stages x widths, and grow by little with N; folding
// four steps into a clock costs logic, not registers.
BOOST_AUTO_TEST_CASE(iterative_tables_trade_area_for_throughput) {
    const Table pipelined = orientation_table(), iterative = orientation_table("_iterative"),
                folded = orientation_table("_folded");
    for (const Table* t : {&iterative, &folded}) {
        BOOST_TEST((t->columns == pipelined.columns));
        BOOST_TEST(t->rows.size() >= 10u);
    }
    for (long n : {4L, 8L, 14L, 21L}) {
        BOOST_TEST_CONTEXT("N = " << n) {
            const auto &p = pipelined.rows.at({n, 14}), &i = iterative.rows.at({n, 14}), &f = folded.rows.at({n, 14});
            BOOST_TEST(i.at("registers") * 5 < p.at("registers"));
            BOOST_TEST(i.at("aluts") < f.at("aluts"));
            BOOST_TEST(f.at("aluts") < p.at("aluts"));
            BOOST_TEST(i.at("dsps") == 2);  // the two multipliers, as the pipeline's
            BOOST_TEST(f.at("dsps") == 2);
            BOOST_TEST(i.at("memory_bits") == 0);
        }
    }
    BOOST_TEST(iterative.rows.at({21, 14}).at("registers") < 2 * iterative.rows.at({8, 14}).at("registers"));
}

// The moments unit folded: fewer adders and registers at every step of C (a slot's line sums
// and its tree for each C lines), paid for in C:1 multiplexers on RB1, so the ALUTs fall by far
// less than C; no DSP, no memory.
BOOST_AUTO_TEST_CASE(moments_table_trades_adders_for_multiplexers) {
    const Table t = committed_table("modules/feature_detection/rtl/synth_results_moments.csv", 1);
    BOOST_TEST((t.columns == std::vector<std::string>{"C", "aluts", "registers", "dsps", "memory_bits"}));
    long prev_aluts = 0, prev_registers = 0;
    for (long c : {16L, 8L, 4L, 2L, 1L}) {
        if (!t.rows.count({c})) continue;
        BOOST_TEST_CONTEXT("C = " << c) {
            const auto& r = t.rows.at({c});
            BOOST_TEST(r.at("aluts") > prev_aluts);
            BOOST_TEST(r.at("registers") > prev_registers);
            BOOST_TEST(r.at("dsps") == 0);
            BOOST_TEST(r.at("memory_bits") == 0);
            prev_aluts = r.at("aluts");
            prev_registers = r.at("registers");
        }
    }
    BOOST_TEST(t.rows.at({16}).at("aluts") * 16 > t.rows.at({1}).at("aluts"));
}

BOOST_AUTO_TEST_CASE(descriptor_table_is_linear_in_its_lanes) {
    const Table table = descriptor_table();
    const auto& t1 = table.rows.at({1, 14, 15});
    const auto& t8 = table.rows.at({8, 14, 15});
    const auto& t32 = table.rows.at({32, 14, 15});
    // One lane's cost from T = 1 and 8 predicts T = 32 within a few cells (the shared part
    // is the same; only constants at the lanes' ports may differ).
    for (const char* r : {"aluts", "registers"}) {
        const double lane = (t8.at(r) - t1.at(r)) / 7.0, shared = t1.at(r) - lane;
        BOOST_TEST(double(t32.at(r)) == shared + 32 * lane, boost::test_tools::tolerance(0.01));
        BOOST_TEST(lane > 0);
    }
    BOOST_TEST(table.rows.at({8, 14, 22}).at("aluts") > 1.5 * t8.at("aluts"));  // 2025:1 read ports instead of 961:1
    BOOST_TEST(table.rows.at({8, 20, 15}).at("aluts") > table.rows.at({8, 6, 15}).at("aluts"));
}
