// Reading camera frames: PNG (libspng), JPEG (libjpeg-turbo) and binary PGM, converted to 8-bit
// gray exactly as OpenCV's imread + cvtColor(BGR2GRAY) would (the validation tests compare them),
// with every failure turned into a message that names the file and the problem. OpenCV is not
// used here: its imgcodecs pulls in about 140 shared libraries and half a second of start-up.
// Plain C++ (orbvp::model), so a user of the reference model reads frames as orbvp does.
#pragma once
#include <string>

#include "modules/common/gray_image.hpp"
#include "tlm/config/param_set.hpp"

namespace orbvp {

// Bad input: an image file that cannot be read, named with the reason (exit 2 in the program).
class ImageError : public BadInput {
public:
    using BadInput::BadInput;
};

// Larger claims are refused before anything is allocated: a frame of the platform is at most
// 8192 pixels a side, a photograph rarely more than this.
constexpr int kMaxDecodedSide = 16384;

struct ImageHeader {
    int width = 0, height = 0;
};

// The size from the file's header, and the file's trailer checked (a cut-off PNG or JPEG is
// refused here, before a simulation needs its pixels), and a PNG's chunk CRCs (a damaged PNG
// too). Throws ImageError.
ImageHeader read_image_header(const std::string& path);

// Throws ImageError: missing, a folder, empty, truncated, undecodable, unsupported, too large.
GrayImage load_gray_image(const std::string& path);

}  // namespace orbvp
