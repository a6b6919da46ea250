// The study and documentation commands, run as a user runs them: `orbvp wordlength` (the paper's
// Fig. 5: CSV + PNG), `orbvp params` and `orbvp regmap` (the tables of docs/parameters.md and docs/registers.md).
#define BOOST_TEST_MODULE tools_cli
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "tests/cli/cli_support.hpp"

#ifndef ORBVP_BIN
#error "ORBVP_BIN (path of the orbvp program) must be defined by the build"
#endif

namespace fs = std::filesystem;

namespace {

using orbvp::test::slurp;

const orbvp::test::ScratchDir& scratch() {
    static const orbvp::test::ScratchDir s("tools");
    return s;
}

struct Run {
    int code;
    std::string out;  // stdout and stderr
};
Run run(const std::string& args) {
    const orbvp::test::CliRun r = orbvp::test::run_program(ORBVP_BIN, args, scratch());
    return {r.code, r.output()};
}

}  // namespace

BOOST_AUTO_TEST_CASE(wordlength_study) {
    const fs::path out = scratch().dir / "wl";
    const Run r = run("wordlength tests/data/tum_fr1_desk -o " + out.string());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.out);
    std::istringstream csv(slurp(out / "wordlength.csv"));
    std::string line;
    std::getline(csv, line);
    BOOST_TEST(line == "N,max_error,mean_error");
    std::vector<double> max_err, mean_err;
    for (int n = 4; std::getline(csv, line); ++n) {
        int got;
        double mx, mn;
        BOOST_REQUIRE(std::sscanf(line.c_str(), "%d,%lf,%lf", &got, &mx, &mn) == 3);
        BOOST_TEST(got == n);
        BOOST_TEST(mn <= mx);
        max_err.push_back(mx);
        mean_err.push_back(mn);
    }
    BOOST_REQUIRE(max_err.size() == 18u);  // N = 4 .. 21
    // Each bit halves the error until the fixed-point floor of sin/cos (paper Fig. 5's shape).
    for (std::size_t i = 1; i < 10; ++i) BOOST_TEST(max_err[i] < 0.7 * max_err[i - 1], "N=" << i + 4);
    BOOST_TEST(max_err[4] > 0.05);  // N = 8: visible ...
    BOOST_TEST(max_err[4] < 0.5);   // ... but under half a pixel
    BOOST_TEST(max_err.back() < 0.002);
    const std::string png = slurp(out / "wordlength.png");
    BOOST_REQUIRE(png.size() > 1000u);
    BOOST_TEST(png.compare(1, 3, "PNG") == 0);
    BOOST_TEST(!fs::exists(out / "wordlength.gp"));  // the script is not left behind
}

BOOST_AUTO_TEST_CASE(wordlength_bad_input_writes_nothing) {
    const fs::path out = scratch().dir / "wl_bad";
    const Run r = run("wordlength /nonexistent/frames -o " + out.string());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.out.find("/nonexistent/frames") != std::string::npos, r.out);
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(params_table_lists_the_fixed_keys) {
    const Run r = run("params");
    BOOST_REQUIRE(r.code == 0);
    for (const char* key : {"pyramid.levels", "pyramid.scale", "fast.threshold", "orientation.word_length",
                            "features.max_per_level", "clock.hz"})
        BOOST_TEST(r.out.find(std::string("| `") + key + "` |") != std::string::npos, key);
}

BOOST_AUTO_TEST_CASE(regmap_table) {
    const Run r = run("regmap");
    BOOST_REQUIRE(r.code == 0);
    BOOST_TEST(r.out.find("| 0x000 | ID | RO | 0x4F524231 |") != std::string::npos, r.out);
    BOOST_TEST(r.out.find("| 0x00C | STATUS | W1C |") != std::string::npos);
    BOOST_TEST(r.out.find("| 0x100 | FEATURES_L0 | RO |") != std::string::npos);
}
