// The firmwares on the ISS against the task model on the paper's scenarios: the driver's
// firmware on scenarios/fang2017.yaml, and ORB in software (extractor.engine=arm) on all eight
// frames of scenarios/fang2017_krait.yaml: equal frames.
#define BOOST_TEST_MODULE test_iss_fang
#include <boost/test/unit_test.hpp>

#include "tests/iss/iss_runs.hpp"

BOOST_AUTO_TEST_CASE(fang2017_firmware_equals_task_model) {
    const orbvp::test::ScratchDir tmp("iss_fang");
    const std::string sc = "scenarios/fang2017.yaml";
    orbvp::test::same_frames(orbvp::test::run_ok(tmp, sc, "task", ""),
                             orbvp::test::run_ok(tmp, sc, "iss", "--set cpu.model=iss"));
}

BOOST_AUTO_TEST_CASE(krait_software_orb_equals_reference_model) {
    const orbvp::test::ScratchDir tmp("iss_fang_krait");
    const std::string sc = "scenarios/fang2017_krait.yaml";
    orbvp::test::same_frames(orbvp::test::run_ok(tmp, sc, "task", ""),
                             orbvp::test::run_ok(tmp, sc, "iss", "--set cpu.model=iss"));
}
