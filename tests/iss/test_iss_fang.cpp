// The firmware on the ISS against the task model on scenarios/fang2017.yaml: equal frames.
#define BOOST_TEST_MODULE test_iss_fang
#include <boost/test/unit_test.hpp>

#include "tests/iss/iss_runs.hpp"

BOOST_AUTO_TEST_CASE(fang2017_firmware_equals_task_model) {
    const orbvp::test::ScratchDir tmp("iss_fang");
    const std::string sc = "scenarios/fang2017.yaml";
    orbvp::test::same_frames(orbvp::test::run_ok(tmp, sc, "task", ""),
                             orbvp::test::run_ok(tmp, sc, "iss", "--set cpu.model=iss"));
}
