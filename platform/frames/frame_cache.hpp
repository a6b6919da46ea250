// Decoded frames kept in a folder, so that many runs of the same frames (a sweep's points, an
// uncertainty study's samples: each its own `orbvp run` process) decode each file once. An
// entry is named by the file's absolute path, size and modification time and the size it was
// resized to; it holds a header and the raw pixels. An entry that is missing, short or from
// another format is decoded again; an entry is written to a temporary name and renamed, so a
// run that reads it never sees half of one, whatever other runs do at the same time.
#pragma once
#include <optional>
#include <string>

#include "modules/common/gray_image.hpp"

namespace orbvp {

class FrameCache {
public:
    // `folder`: made when the first entry is stored; "" is no cache (load finds nothing, store
    // keeps nothing).
    explicit FrameCache(std::string folder) : folder_(std::move(folder)) {}

    // The decode of `file` at width x height (0 x 0: its own size), when an entry for it is there.
    std::optional<GrayImage> load(const std::string& file, int width, int height) const;
    // Keeps `image`, the decode of `file` at width x height. A cache that cannot be written costs
    // only the decoding next time: false, and nothing is left behind.
    bool store(const std::string& file, int width, int height, const GrayImage& image) const;

private:
    std::string entry(const std::string& file, int width, int height) const;  // "" when `file` is gone
    std::string folder_;
};

}  // namespace orbvp
