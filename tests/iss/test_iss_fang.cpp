// The firmwares on the ISS against the task model on the paper's scenarios: the driver's
// firmware on scenarios/fang2017.yaml, and ORB in software (extractor.engine=arm) on all eight
// frames of scenarios/fang2017_krait.yaml: equal frames.
#define BOOST_TEST_MODULE test_iss_fang
#include <boost/test/unit_test.hpp>

#include <regex>

#include "tests/iss/iss_runs.hpp"

BOOST_AUTO_TEST_CASE(fang2017_firmware_equals_task_model) {
    const orbvp::test::ScratchDir tmp("iss_fang");
    const std::string sc = "scenarios/fang2017.yaml";
    orbvp::test::same_frames(orbvp::test::run_ok(tmp, sc, "task", ""),
                             orbvp::test::run_ok(tmp, sc, "iss", "--set cpu.model=iss"));
}

// With the counts it measures: the sw_orb.* values of the measured-counts calibration are
// these frames' (to the spec's rounding).
BOOST_AUTO_TEST_CASE(krait_software_orb_equals_reference_model) {
    const orbvp::test::ScratchDir tmp("iss_fang_krait");
    const std::string sc = "scenarios/fang2017_krait.yaml";
    const std::filesystem::path iss = orbvp::test::run_ok(tmp, sc, "iss", "--set cpu.model=iss");
    orbvp::test::same_frames(orbvp::test::run_ok(tmp, sc, "task", ""), iss);
    const nlohmann::json measured = orbvp::test::read_report(iss).at("summary").at("software_orb_measured");
    const std::string spec = orbvp::test::slurp("scenarios/calibration/fang2017_krait_measured.yaml");
    static const std::regex line("sw_orb\\.(\\w+): ([0-9.]+)");
    int checked = 0;
    for (std::sregex_iterator it(spec.begin(), spec.end(), line), end; it != end; ++it, ++checked) {
        const double value = std::stod((*it)[2]), got = measured.at((*it)[1].str()).get<double>();
        BOOST_TEST(std::abs(value - got) <= 0.002 * got, (*it)[1] << ": " << value << " against " << got);
    }
    BOOST_TEST(checked == 6);
}
