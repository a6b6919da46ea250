// `orbvp uncertainty --backend slurm` through a real single-node Slurm that this test starts
// itself (local_slurm.hpp): the study's runs go to job arrays, and its uncertainty.json equals
// the same study's run on this machine, to the byte.
#define BOOST_TEST_MODULE test_uncertainty_slurm
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/local_slurm.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("uncertainty_slurm");
    return t;
}

std::string uncertainty(const std::string& args) {
    const auto r = orbvp::test::run_program(ORBVP_BIN, "uncertainty " + args, tmp());
    BOOST_TEST_INFO("orbvp uncertainty " << args << ": " << r.output());
    BOOST_TEST(r.code == 0);
    return r.output();
}

}  // namespace

BOOST_AUTO_TEST_CASE(study_through_job_arrays) {
    // the parameters' assumptions only (as test_uncertainty_cli): 1 + 4 + 2 x 12 short runs
    const std::string tech = tmp() / "unranged.yaml";
    std::ofstream(tech) << std::regex_replace(slurp("scenarios/tech/stratix_v.yaml"),
                                              std::regex(R"(range: \{[^}]*\}, )"), "");
    const std::string sc =
        orbvp::test::tum_scenario(tmp(), "one.yaml", "one", 1, "parameters:\n  power.technology: " + tech + "\n");
    const fs::path local = tmp().dir / "local", slurm = tmp().dir / "slurm_out";
    uncertainty(sc + " -o " + local.string() + " -n 4 -j 2");
    orbvp::test::LocalSlurm cluster(tmp().dir / "slurm");
    const std::string out = uncertainty(sc + " -o " + slurm.string() + " -n 4 --backend slurm --chunk 8");
    BOOST_TEST(out.find("job array of") != std::string::npos, out);
    BOOST_TEST(slurp(slurm / "uncertainty.json") == slurp(local / "uncertainty.json"));
}
