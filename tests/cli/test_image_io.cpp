// Frame decoding without OpenCV (libspng, libjpeg-turbo, PGM) gives the pixels OpenCV's imread +
// cvtColor(BGR2GRAY) gave, on every bundled photograph and on colour, 16-bit, alpha, JPEG and
// PGM versions of them; bad files are refused with their name; frame sequences repeat and
// resize as the scenario asks.
#define BOOST_TEST_MODULE test_image_io
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "modules/resize/resize_kernel.hpp"
#include <nlohmann/json.hpp>

#include "platform/frames/frame_sequence.hpp"
#include "platform/host/input_error.hpp"
#include "modules/common/image_io.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace orbvp;

namespace {

const test::ScratchDir& tmp() {
    static const test::ScratchDir t("image_io");
    return t;
}

// What orbvp's reader did with OpenCV, and what the validation tests still read frames with.
cv::Mat opencv_gray(const std::string& path) {
    cv::Mat m = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    BOOST_REQUIRE_MESSAGE(!m.empty(), path);
    if (m.depth() != CV_8U) m.convertTo(m, CV_8U, m.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    if (m.channels() == 3) cv::cvtColor(m, m, cv::COLOR_BGR2GRAY);
    else if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2GRAY);
    return m;
}

void expect_same_pixels(const std::string& path) {
    BOOST_TEST_CONTEXT(path) {
        const cv::Mat ref = opencv_gray(path);
        const GrayImage g = load_gray_image(path);
        BOOST_REQUIRE(g.width == ref.cols);
        BOOST_REQUIRE(g.height == ref.rows);
        std::size_t differ = 0;
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) differ += g.at(x, y) != ref.at<std::uint8_t>(y, x);
        BOOST_TEST(differ == 0u);
        const ImageHeader h = read_image_header(path);
        BOOST_TEST(h.width == g.width);
        BOOST_TEST(h.height == g.height);
    }
}

std::vector<std::string> bundled() {
    std::vector<std::string> files;
    for (const char* dir : {"scenarios/frames/tum_fr3_office", "tests/data/tum_fr1_desk", "tests/data/oxford/graf",
                            "tests/data/oxford/boat"})
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".png") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// A colour picture from three real frames as its channels (so B, G and R differ everywhere).
cv::Mat colour() {
    const auto f = bundled();
    std::vector<cv::Mat> ch{cv::imread(f[0], cv::IMREAD_GRAYSCALE), cv::imread(f[5], cv::IMREAD_GRAYSCALE),
                            cv::imread(f[10], cv::IMREAD_GRAYSCALE)};
    cv::Mat bgr;
    cv::merge(ch, bgr);
    return bgr;
}

std::string write(const std::string& name, const cv::Mat& m, const std::vector<int>& params = {}) {
    const std::string p = tmp() / name;
    BOOST_REQUIRE(cv::imwrite(p, m, params));
    return p;
}

std::string refused(const std::string& path) {
    try {
        load_gray_image(path);
    } catch (const ImageError& e) {
        return e.what();
    }
    return "accepted";
}

std::vector<unsigned char> bytes_of(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string write_bytes(const std::string& name, const std::vector<unsigned char>& b) {
    const std::string p = tmp() / name;
    std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
    return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(bundled_photographs_decode_as_opencv_did) {
    const auto files = bundled();
    BOOST_TEST(files.size() == 26u);
    for (const auto& f : files) expect_same_pixels(f);
}

BOOST_AUTO_TEST_CASE(colour_16_bit_alpha_jpeg_and_pgm_decode_as_opencv_did) {
    const cv::Mat bgr = colour();
    expect_same_pixels(write("colour.png", bgr));
    cv::Mat bgra;
    cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
    expect_same_pixels(write("alpha.png", bgra));
    cv::Mat wide;
    bgr.convertTo(wide, CV_16U, 257.0, 3.0);
    expect_same_pixels(write("colour16.png", wide));
    cv::Mat gray16;
    cv::cvtColor(bgr, gray16, cv::COLOR_BGR2GRAY);
    gray16.convertTo(gray16, CV_16U, 251.0);
    expect_same_pixels(write("gray16.png", gray16));
    expect_same_pixels(write("colour.jpg", bgr, {cv::IMWRITE_JPEG_QUALITY, 90}));
    cv::Mat gray;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    expect_same_pixels(write("gray.jpg", gray, {cv::IMWRITE_JPEG_QUALITY, 80}));
    expect_same_pixels(write("gray.pgm", gray));
    expect_same_pixels(write("gray16.pgm", gray16));
}

BOOST_AUTO_TEST_CASE(bad_images_are_refused_with_their_name) {
    const std::string frame = bundled().front();
    std::vector<unsigned char> png = bytes_of(frame);
    // IHDR width and height (big endian at bytes 16 and 20) claiming 100000 x 100000 pixels.
    std::vector<unsigned char> huge = png;
    for (int at : {16, 20}) {
        huge[std::size_t(at)] = 0;
        huge[std::size_t(at) + 1] = 0x01;
        huge[std::size_t(at) + 2] = 0x86;
        huge[std::size_t(at) + 3] = 0xA0;
    }
    const std::string huge_png = write_bytes("huge.png", huge);
    BOOST_TEST(refused(huge_png).find(huge_png + ": header claims 100000x100000 pixels") == 0u, refused(huge_png));
    BOOST_CHECK_THROW(read_image_header(huge_png), ImageError);
    const std::string cut = write_bytes("cut.png", {png.begin(), png.begin() + std::ptrdiff_t(png.size() / 2)});
    BOOST_TEST(refused(cut).find("cut.png: truncated PNG") != std::string::npos, refused(cut));
    BOOST_CHECK_THROW(read_image_header(cut), ImageError);
    std::vector<unsigned char> corrupt = png;
    for (std::size_t i = 200; i < 400; ++i) corrupt[i] ^= 0x5A;
    const std::string bad = write_bytes("corrupt.png", corrupt);
    BOOST_TEST(refused(bad).find("corrupt.png: corrupt or truncated PNG") != std::string::npos, refused(bad));
    const std::vector<unsigned char> jpg = bytes_of(write("whole.jpg", colour()));
    const std::string cut_jpg = write_bytes("cut.jpg", {jpg.begin(), jpg.begin() + std::ptrdiff_t(jpg.size() / 2)});
    BOOST_TEST(refused(cut_jpg).find("cut.jpg: truncated JPEG") != std::string::npos, refused(cut_jpg));
    const std::string cut_pgm =
        write_bytes("cut.pgm", {'P', '5', '\n', '6', '4', ' ', '6', '4', '\n', '2', '5', '5', '\n', 0, 0});
    BOOST_TEST(refused(cut_pgm).find("cut.pgm: truncated PGM") != std::string::npos, refused(cut_pgm));
    const std::string text = write_bytes("text.png", {'h', 'e', 'l', 'l', 'o'});
    BOOST_TEST(refused(text).find("text.png: not a readable image") != std::string::npos, refused(text));
    const std::string empty = write_bytes("empty.png", {});
    BOOST_TEST(refused(empty).find("empty.png: file is empty") != std::string::npos);
    BOOST_TEST(refused(tmp() / "missing.png").find("missing.png: no such file") != std::string::npos);
    BOOST_TEST(refused(tmp().dir.string()).find("is a folder") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(frame_sequence_repeats_resizes_and_keeps_one_frame) {
    const auto files = bundled();
    const std::vector<std::string> cycled{files[0], files[1], files[0], files[1], files[0]};
    const FrameSequence seq(cycled, 1280, 720);
    BOOST_TEST(seq.size() == 5);
    BOOST_TEST(seq.width() == 1280);
    BOOST_TEST(seq.height() == 720);
    const GrayImage src = load_gray_image(files[1]);
    const GrayImage expected =
        BilinearResizer(src.width, src.height, 1280, 720, ResizeRule::LinearExact, 1.0).resize(src);
    BOOST_TEST((seq.frame(3).pixels == expected.pixels));
    // The resize is OpenCV's INTER_LINEAR_EXACT, upwards too.
    cv::Mat up;
    cv::resize(cv::imread(files[1], cv::IMREAD_GRAYSCALE), up, cv::Size(1280, 720), 0, 0, cv::INTER_LINEAR_EXACT);
    BOOST_TEST((std::vector<std::uint8_t>(up.data, up.data + up.total()) == expected.pixels));
    BOOST_TEST(
        (seq.frame(4).pixels ==
         BilinearResizer(640, 480, 1280, 720, ResizeRule::LinearExact, 1.0).resize(load_gray_image(files[0])).pixels));
    // Different sizes without frames.resize are refused, naming the odd one.
    try {
        FrameSequence({files[0], std::string("tests/data/oxford/graf/img1.png")});
        BOOST_ERROR("accepted");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("must have the size of the first") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(command_line_refuses_a_huge_header_and_runs_resized_repeated_frames) {
    std::vector<unsigned char> png = bytes_of(bundled().front());
    for (int at : {16, 20}) {  // 100000 x 100000
        png[std::size_t(at) + 1] = 0x01;
        png[std::size_t(at) + 2] = 0x86;
        png[std::size_t(at) + 3] = 0xA0;
    }
    const std::string huge = write_bytes("huge_cli.png", png);
    const auto ex = test::run_program(ORBVP_BIN, "extract " + huge + " -o " + (tmp() / "huge.csv"), tmp());
    BOOST_TEST(ex.code == 2);
    BOOST_TEST(ex.err.find(huge + ": header claims 100000x100000 pixels") != std::string::npos, ex.err);
    BOOST_TEST(!fs::exists(tmp() / "huge.csv"));
    const std::string sc = tmp() / "huge.yaml";
    std::ofstream(sc) << "frames:\n  files: [" << fs::absolute(bundled().front()).string() << ", " << huge << "]\n";
    const auto run = test::run_program(ORBVP_BIN, "run " + sc + " -o " + (tmp() / "huge_out"), tmp());
    BOOST_TEST(run.code == 2);
    BOOST_TEST(run.err.find(huge + ": header claims") != std::string::npos, run.err);
    BOOST_TEST(!fs::exists(tmp() / "huge_out"));

    // Two frames cycled to five and scaled to 320x240 (a size the default buffers take).
    const std::string small = tmp() / "small.yaml";
    std::ofstream(small) << "frames:\n  folder: " << fs::absolute("scenarios/frames/tum_fr3_office").string()
                         << "\n  count: 2\n  repeat: 5\n  resize: 320x240\n";
    const auto ok = test::run_program(ORBVP_BIN, "run " + small + " -o " + (tmp() / "small_out"), tmp());
    BOOST_REQUIRE_MESSAGE(ok.code == 0, ok.output());
    const auto rep = nlohmann::json::parse(test::slurp(tmp().dir / "small_out" / "report.json"));
    BOOST_REQUIRE(rep["frames"].size() == 5u);
    BOOST_TEST(rep["frames"][0]["source"] == rep["frames"][2]["source"]);
    BOOST_TEST(rep["frames"][1]["source"] == rep["frames"][3]["source"]);
    BOOST_TEST(rep["frames"][0]["source"] != rep["frames"][1]["source"]);
    BOOST_TEST(rep["frames"][0]["features_per_level"] == rep["frames"][4]["features_per_level"]);
    BOOST_TEST(rep["parameters"]["frame.max_width"] == 640);

    for (const auto& [text, needle] :
         {std::pair<std::string, std::string>{"  resize: 12x\n", ":4: 'frames.resize': expected WxH"},
          {"  resize: 20000x20\n", ":4: 'frames.resize'"},
          {"  repeat: 0\n", ":4: 'frames.repeat': expected a positive integer"}}) {
        const std::string bad = tmp() / "bad_frames.yaml";
        std::ofstream(bad) << "frames:\n  folder: " << fs::absolute("scenarios/frames/tum_fr3_office").string()
                           << "\n  count: 2\n"
                           << text;
        const auto r = test::run_program(ORBVP_BIN, "run " + bad + " -o " + (tmp() / "bad_out"), tmp());
        BOOST_TEST(r.code == 2);
        BOOST_TEST(r.err.find("bad_frames.yaml" + needle) != std::string::npos, r.err);
    }
}
