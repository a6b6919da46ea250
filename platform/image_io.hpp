// Reading camera frames: any image OpenCV can decode, converted to 8-bit gray, with every failure
// turned into a message that names the file and the problem.
#pragma once
#include <stdexcept>
#include <string>

#include "modules/common/gray_image.hpp"

namespace orbvp {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws InputError: missing, a folder, empty, truncated, undecodable.
GrayImage load_gray_image(const std::string& path);

}  // namespace orbvp
