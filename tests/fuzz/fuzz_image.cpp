// Fuzz target: the frame decoders (modules/common/image_io: PNG, JPEG, PGM), as `orbvp run` checks a
// user's file before simulating (read_image_header) and decodes it (load_gray_image). Any input
// either decodes to a gray image of the size its header claims or is refused with ImageError;
// anything else escaping, or a memory error, is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "modules/common/image_io.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const orbvp::fuzz::MemoryFile file(data, size);
    try {
        const orbvp::ImageHeader h = orbvp::read_image_header(file.path());
        const orbvp::GrayImage g = orbvp::load_gray_image(file.path());
        if (g.width != h.width || g.height != h.height || g.width <= 0 || g.height <= 0 ||
            g.pixels.size() != std::size_t(g.width) * std::size_t(g.height))
            std::abort();
    } catch (const orbvp::ImageError&) {
    }
    return 0;
}
