// The default scenario's figures, pinned: `orbvp run scenarios/default.yaml` must reproduce the
// cycles, features, tracking, energy and resources recorded in tests/golden/default.json.
// Integers (cycles, counts, resources) must be equal; floats (times, energies, power) agree to
// the relative tolerance stored in the file. A change that moves them on purpose regenerates the
// file with `cmake --build build --target update_golden` (this suite run with `-- --update`),
// and the diff of default.json shows what moved.
#define BOOST_TEST_MODULE test_golden
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

#ifndef ORBVP_BIN
#error "ORBVP_BIN (path of the orbvp program) must be defined by the build"
#endif
#ifndef ORBVP_GOLDEN
#error "ORBVP_GOLDEN (path of the golden file) must be defined by the build"
#endif

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Loose enough for a different compiler's rounding order, tight enough that any change of a
// model coefficient shows.
constexpr double kRelativeTolerance = 1e-6;

std::string fnv1a(const std::string& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

json pick(const json& from, std::initializer_list<const char*> keys) {
    json out = json::object();
    for (const char* k : keys)
        if (from.contains(k)) out[k] = from.at(k);
    return out;
}

// The figures of a run that the golden file pins (the report's wall-clock figures are left out).
json golden_projection(const json& report, const fs::path& outdir) {
    json g;
    g["float_relative_tolerance"] = kRelativeTolerance;
    g["summary"] = pick(report.at("summary"),
                        {"frames", "latency_ms", "throughput_fps", "energy_per_frame_mj", "dynamic_energy_per_frame_mj",
                         "static_power_w", "avg_power_w", "features_per_frame", "skipped_frames"});
    g["frames"] = json::array();
    for (const json& f : report.at("frames")) {
        json p = pick(f, {"index", "source", "accelerator_cycles", "latency_ms", "features_per_level",
                          "dropped_per_level", "tracked_matches", "descriptor_distances", "energy_mj"});
        char name[40];
        std::snprintf(name, sizeof name, "frame_%04d.csv", f.at("index").get<int>());
        p["features_csv_fnv1a"] = fnv1a(orbvp::test::slurp(outdir / "features" / name));
        g["frames"].push_back(p);
    }
    for (const auto& [block, m] : report.at("modules").items())
        g["modules"][block] =
            pick(m, {"busy_cycles", "stall_cycles", "energy_per_frame_mj", "clocked_energy_per_frame_mj"});
    g["resources"] = pick(report.at("resources"), {"blocks", "total"});
    return g;
}

// Compares `actual` with `expected` recursively; every difference is one failed check naming its
// JSON path.
void compare(const json& expected, const json& actual, const std::string& path) {
    if (expected.is_object()) {
        BOOST_TEST_REQUIRE(actual.is_object(), path << ": expected an object, got " << actual.dump());
        for (const auto& [k, v] : expected.items()) {
            BOOST_TEST(actual.contains(k), path << "/" << k << ": missing");
            if (actual.contains(k)) compare(v, actual.at(k), path + "/" + k);
        }
        for (const auto& [k, v] : actual.items())
            BOOST_TEST(expected.contains(k), path << "/" << k << ": not in the golden file (" << v.dump() << ")");
    } else if (expected.is_array()) {
        BOOST_TEST_REQUIRE(actual.is_array(), path << ": expected an array, got " << actual.dump());
        BOOST_TEST(actual.size() == expected.size(),
                   path << ": " << actual.size() << " entries, golden " << expected.size());
        for (std::size_t i = 0; i < std::min(actual.size(), expected.size()); ++i)
            compare(expected[i], actual[i], path + "/" + std::to_string(i));
    } else if (expected.is_number_float() || actual.is_number_float()) {
        BOOST_TEST_REQUIRE(actual.is_number(), path << ": expected a number, got " << actual.dump());
        const double e = expected.get<double>(), a = actual.get<double>();
        BOOST_TEST(std::fabs(a - e) <= kRelativeTolerance * std::max(std::fabs(e), 1e-12),
                   path << ": " << a << ", golden " << e);
    } else {
        BOOST_TEST(actual == expected, path << ": " << actual.dump() << ", golden " << expected.dump());
    }
}

bool update_requested() {
    const auto& suite = boost::unit_test::framework::master_test_suite();
    for (int i = 1; i < suite.argc; ++i)
        if (std::string(suite.argv[i]) == "--update") return true;
    return false;
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_scenario_matches_golden) {
    const orbvp::test::ScratchDir scratch("golden");
    const fs::path out = scratch.dir / "default";
    const orbvp::test::CliRun r =
        orbvp::test::run_program(ORBVP_BIN, "run scenarios/default.yaml -o '" + out.string() + "'", scratch);
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    const json actual = golden_projection(json::parse(orbvp::test::slurp(out / "report.json")), out);
    if (update_requested()) {
        std::ofstream(ORBVP_GOLDEN) << actual.dump(2) << "\n";
        BOOST_TEST_MESSAGE("wrote " << ORBVP_GOLDEN << ": review the change with git diff");
    }
    BOOST_TEST_REQUIRE(fs::is_regular_file(ORBVP_GOLDEN), ORBVP_GOLDEN << " is missing");
    compare(json::parse(orbvp::test::slurp(ORBVP_GOLDEN)), actual, "");
}
