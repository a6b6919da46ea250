#include "platform/image_io.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace orbvp {
namespace fs = std::filesystem;

GrayImage load_gray_image(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, expected an image file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be read (permissions?)");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) throw InputError(path + ": file is empty");
    // libjpeg decodes a cut-off JPEG into a grey-padded image with only a warning: require the
    // end-of-image marker so a truncated frame is refused, not silently half-grey.
    if (bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8) {
        std::size_t end = bytes.size();
        while (end > 2 && bytes[end - 1] == 0) --end;
        if (end < 4 || bytes[end - 2] != 0xFF || bytes[end - 1] != 0xD9)
            throw InputError(path + ": truncated JPEG (no end-of-image marker)");
    }
    cv::Mat m = cv::imdecode(bytes, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    if (m.empty()) throw InputError(path + ": not a readable image (unknown format, corrupt or truncated)");
    if (m.depth() != CV_8U) {
        double scale = m.depth() == CV_16U ? 1.0 / 257.0 : 1.0;
        m.convertTo(m, CV_8U, scale);
    }
    if (m.channels() == 3) cv::cvtColor(m, m, cv::COLOR_BGR2GRAY);
    else if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2GRAY);
    else if (m.channels() != 1) throw InputError(path + ": " + std::to_string(m.channels()) + " channels, expected 1, 3 or 4");
    GrayImage g(m.cols, m.rows);
    for (int y = 0; y < m.rows; ++y) std::copy(m.ptr<std::uint8_t>(y), m.ptr<std::uint8_t>(y) + m.cols, g.row(y));
    return g;
}

}  // namespace orbvp
