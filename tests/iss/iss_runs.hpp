// Runs of the orbvp program for the ISS suites: a scenario once with the task model and once
// with the firmware on the ISS, and the check that both gave the same frames.
#pragma once
#include <filesystem>
#include <string>

#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace orbvp::test {

inline nlohmann::json read_report(const std::filesystem::path& out) {
    return nlohmann::json::parse(slurp(out / "report.json"));
}

// OUTDIR of `orbvp run scenario -o scratch/tag sets`, which must succeed.
inline std::filesystem::path run_ok(const ScratchDir& scratch, const std::string& scenario, const std::string& tag,
                                    const std::string& sets) {
    const std::filesystem::path out = scratch.dir / tag;
    const CliRun r = run_program(ORBVP_BIN, "run " + scenario + " -o " + out.string() + " " + sets, scratch);
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    return out;
}

// The firmware's frames equal the task model's: the same statuses, registers read after each
// wait, counts, tracking, and feature files byte for byte.
inline void same_frames(const std::filesystem::path& task, const std::filesystem::path& iss) {
    const nlohmann::json a = read_report(task), b = read_report(iss);
    BOOST_TEST_REQUIRE(a["frames"].size() == b["frames"].size());
    for (std::size_t i = 0; i < a["frames"].size(); ++i) {
        const nlohmann::json &fa = a["frames"][i], &fb = b["frames"][i];
        BOOST_TEST_CONTEXT("frame " << i) {
            for (const char* k : {"index", "status", "features_per_level", "dropped_per_level", "accelerator_cycles",
                                  "tracked_matches", "descriptor_distances"})
                BOOST_TEST(fa[k] == fb[k], k << ": " << fa[k] << " vs " << fb[k]);
            // The STATUS read after the interrupt may differ in BUSY alone: the Control Unit
            // clears it at END, a few cycles after SIGNAL, and the firmware reads STATUS its
            // instructions later than the task model does.
            nlohmann::json ga = fa.value("fault", nlohmann::json()), gb = fb.value("fault", nlohmann::json());
            for (nlohmann::json* g : {&ga, &gb})
                if (g->contains("status_register"))
                    (*g)["status_register"] = (*g)["status_register"].get<unsigned>() & ~1u;  // STATUS_BUSY
            BOOST_TEST(ga == gb, ga << " vs " << gb);
            BOOST_TEST(!fa.contains("cpu_instructions"));
            if (fb["status"] == "ok") BOOST_TEST(fb["cpu_instructions"].get<long long>() > 0);
        }
    }
    for (const auto& e : std::filesystem::directory_iterator(task / "features"))
        BOOST_TEST(slurp(e.path()) == slurp(iss / "features" / e.path().filename()), e.path().filename());
    BOOST_TEST(std::filesystem::exists(iss / "console.log"));
}

}  // namespace orbvp::test
