// `orbvp extract IMAGE [--set k=v] -o OUT.csv`, run as a user runs it (the built program's path
// comes from CMake as ORBVP_BIN): every bad input gives exit code 2, a message naming the
// problem, and no output at all (neither OUT.csv nor its OUT.json sidecar); a good run writes
// the documented CSV.
#define BOOST_TEST_MODULE extract_cli
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <sys/wait.h>

#include "tests/cli/cli_support.hpp"
#include "tests/model/test_support.hpp"

#ifndef ORBVP_BIN
#error "ORBVP_BIN (path of the orbvp program) must be defined by the build"
#endif

using namespace orbvp::test;
namespace fs = std::filesystem;

namespace {

const std::string kFrame = "scenarios/frames/tum_fr3_office/1341847980.722988.png";

const ScratchDir& scratch() {
    static const ScratchDir s("cli");
    return s;
}

CliRun run(const std::string& args) { return run_program(ORBVP_BIN, "extract " + args, scratch()); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// A refused input: exit 2, the message names the problem, nothing written.
void expect_refused(const std::string& image, const std::string& sets, const std::vector<std::string>& message_parts) {
    const std::string csv = scratch() / "out.csv", json = scratch() / "out.json";
    fs::remove(csv);
    fs::remove(json);
    const CliRun r = run(quoted(image) + " " + sets + " -o " + quoted(csv));
    BOOST_TEST(r.code == 2, image << " " << sets << ": exit " << r.code);
    for (const auto& part : message_parts)
        BOOST_TEST(r.err.find(part) != std::string::npos, "stderr lacks '" << part << "': " << r.err);
    BOOST_TEST(!fs::exists(csv), image << " " << sets << ": OUT.csv written");
    BOOST_TEST(!fs::exists(json), image << " " << sets << ": OUT.json written");
    // and no staging file left behind
    for (const auto& e : fs::directory_iterator(scratch().dir))
        BOOST_TEST(e.path().filename().string().find(".partial.") == std::string::npos, e.path());
}

std::string write_bytes(const std::string& name, const std::string& bytes) {
    const std::string path = scratch() / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> v;
    std::string cur;
    std::istringstream is(s);
    while (std::getline(is, cur, sep)) v.push_back(cur);
    return v;
}

// Checks a CSV's format; returns its rows per level.
std::vector<int> check_csv(const std::string& path, double scale1) {
    std::ifstream in(path);
    std::string line;
    BOOST_REQUIRE(std::getline(in, line));
    BOOST_TEST(line == "level,x,y,x0,y0,score,angle_deg,descriptor");
    std::vector<int> per_level;
    while (std::getline(in, line)) {
        const auto f = split(line, ',');
        BOOST_REQUIRE_EQUAL(f.size(), 8u);
        const int level = std::stoi(f[0]), x = std::stoi(f[1]), y = std::stoi(f[2]);
        if (int(per_level.size()) <= level) per_level.resize(level + 1, 0);
        ++per_level[level];
        const double s = level == 0 ? 1.0 : std::pow(scale1, level);
        BOOST_TEST_REQUIRE(std::fabs(std::stod(f[3]) - x * s) <= 0.006);
        BOOST_TEST_REQUIRE(std::fabs(std::stod(f[4]) - y * s) <= 0.006);
        BOOST_TEST_REQUIRE(std::stoi(f[5]) >= 20);
        const double angle = std::stod(f[6]);
        BOOST_TEST_REQUIRE((angle >= 0.0 && angle < 360.0), line);
        BOOST_TEST_REQUIRE(f[7].size() == 64u);
        BOOST_TEST_REQUIRE(f[7].find_first_not_of("0123456789abcdef") == std::string::npos, line);
    }
    return per_level;
}

}  // namespace

BOOST_AUTO_TEST_CASE(good_run_writes_documented_csv_and_sidecar) {
    const std::string csv = scratch() / "good.csv", json = scratch() / "good.json";
    const CliRun r = run(quoted(kFrame) + " -o " + quoted(csv));
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
    const auto per_level = check_csv(csv, double(1.2f));
    BOOST_REQUIRE_EQUAL(per_level.size(), 2u);
    BOOST_TEST(per_level[0] == 1101);
    BOOST_TEST(per_level[1] == 808);
    BOOST_REQUIRE(fs::exists(json));
    const auto meta = nlohmann::json::parse(slurp(json));
    BOOST_TEST(meta["parameters"]["fast.threshold"].get<int>() == 20);
    BOOST_TEST(meta["levels"][1]["width"].get<int>() == 533);
    BOOST_TEST(meta["levels"][0]["features"].get<int>() == 1101);
    BOOST_TEST(r.out.find("L0 1101 L1 808 features") != std::string::npos, r.out);
    // Same input, same bytes.
    const std::string again = scratch() / "again.csv";
    BOOST_REQUIRE(run(quoted(kFrame) + " -o " + quoted(again)).code == 0);
    BOOST_TEST(slurp(again) == slurp(csv));
}

BOOST_AUTO_TEST_CASE(parameters_apply) {
    const std::string csv = scratch() / "t40.csv";
    const CliRun r =
        run(quoted(kFrame) + " --set fast.threshold=40 --set features.max_per_level=100 -o " + quoted(csv));
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
    const auto per_level = check_csv(csv, double(1.2f));
    BOOST_TEST(per_level[0] == 100);
    BOOST_TEST(per_level[1] == 100);
    const auto meta = nlohmann::json::parse(slurp(scratch() / "t40.json"));
    BOOST_TEST(meta["parameters"]["fast.threshold"].get<int>() == 40);
    BOOST_TEST(meta["levels"][0]["dropped"].get<int>() > 0);
}

BOOST_AUTO_TEST_CASE(missing_file) { expect_refused(scratch() / "nope.png", "", {"nope.png", "no such file"}); }

BOOST_AUTO_TEST_CASE(folder) { expect_refused(scratch().dir.string(), "", {"is a folder"}); }

BOOST_AUTO_TEST_CASE(empty_file) { expect_refused(write_bytes("empty.png", ""), "", {"empty.png", "file is empty"}); }

BOOST_AUTO_TEST_CASE(truncated_png) {
    const std::string png = slurp(kFrame);
    expect_refused(write_bytes("cut.png", png.substr(0, png.size() / 2)), "", {"cut.png", "truncated PNG"});
}

BOOST_AUTO_TEST_CASE(truncated_jpeg) {
    std::vector<unsigned char> jpg;
    cv::imencode(".jpg", read_gray_mat(kFrame), jpg);
    const std::string bytes(jpg.begin(), jpg.begin() + jpg.size() / 2);
    expect_refused(write_bytes("cut.jpg", bytes), "", {"cut.jpg", "truncated JPEG"});
    // the whole JPEG is fine
    const std::string whole = write_bytes("whole.jpg", std::string(jpg.begin(), jpg.end()));
    BOOST_TEST(run(quoted(whole) + " -o " + quoted(scratch() / "jpg.csv")).code == 0);
}

BOOST_AUTO_TEST_CASE(not_an_image) {
    expect_refused(write_bytes("text.png", "hello, not a picture\n"), "", {"text.png", "not a readable image"});
}

BOOST_AUTO_TEST_CASE(too_small) {
    const std::string p = scratch() / "small.png";
    cv::imwrite(p, cv::Mat(32, 32, CV_8UC1, cv::Scalar(100)));
    expect_refused(p, "", {"small.png", "32x32", "[64, 8192]"});
}

BOOST_AUTO_TEST_CASE(too_large) {
    const std::string p = scratch() / "wide.png";
    cv::imwrite(p, cv::Mat(64, 9000, CV_8UC1, cv::Scalar(100)));
    expect_refused(p, "", {"wide.png", "9000x64", "[64, 8192]"});
}

BOOST_AUTO_TEST_CASE(unknown_key) {
    expect_refused(kFrame, "--set fast.treshold=20", {"unknown parameter 'fast.treshold'", "--set"});
}

BOOST_AUTO_TEST_CASE(bad_value) {
    expect_refused(kFrame, "--set fast.threshold=abc", {"'fast.threshold' = 'abc'", "expected an integer"});
    expect_refused(kFrame, "--set descriptor.rotation=left", {"'descriptor.rotation' = 'left'", "steer, paper"});
    expect_refused(kFrame, "--set fast.threshold", {"expected key=value"});
}

BOOST_AUTO_TEST_CASE(out_of_range_value) {
    expect_refused(kFrame, "--set fast.threshold=300", {"'fast.threshold' = '300'", "[0, 255]"});
    expect_refused(kFrame, "--set pyramid.levels=0", {"'pyramid.levels' = '0'", "[1, 16]"});
}

BOOST_AUTO_TEST_CASE(pattern_file_missing) {
    expect_refused(kFrame, "--set descriptor.pattern=/nonexistent/p.txt", {"descriptor.pattern", "/nonexistent/p.txt"});
}

BOOST_AUTO_TEST_CASE(existing_output_untouched_by_a_failed_run) {
    const std::string csv = scratch() / "keep.csv";
    std::ofstream(csv) << "previous\n";
    const CliRun r = run(quoted(kFrame) + " --set fast.threshold=999 -o " + quoted(csv));
    BOOST_TEST(r.code == 2);
    BOOST_TEST(slurp(csv) == "previous\n");
    BOOST_TEST(!fs::exists(scratch() / "keep.json"));
}

BOOST_AUTO_TEST_CASE(large_4096_square_frame) {
    // Tiled from a real frame (7 x 9 tiles, cropped), written with fast PNG compression.
    const cv::Mat frame = read_gray_mat(kFrame);
    cv::Mat tiled;
    cv::repeat(frame, 9, 7, tiled);
    const std::string p = scratch() / "big.png";
    BOOST_REQUIRE(cv::imwrite(p, tiled(cv::Rect(0, 0, 4096, 4096)), {cv::IMWRITE_PNG_COMPRESSION, 1}));
    const std::string csv = scratch() / "big.csv";
    const CliRun r = run(quoted(p) + " --set features.max_per_level=1000000 -o " + quoted(csv));
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
    const auto per_level = check_csv(csv, double(1.2f));
    BOOST_REQUIRE_EQUAL(per_level.size(), 2u);
    BOOST_TEST_MESSAGE("4096x4096: " << per_level[0] << " + " << per_level[1] << " features");
    BOOST_TEST(per_level[0] > 40 * 1101);  // about 54 tiles' worth of the frame's 1101
    const auto meta = nlohmann::json::parse(slurp(scratch() / "big.json"));
    BOOST_TEST(meta["levels"][1]["width"].get<int>() == 3413);
    BOOST_TEST(meta["levels"][1]["height"].get<int>() == 3413);
}
