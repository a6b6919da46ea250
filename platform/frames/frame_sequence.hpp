// The frames a camera delivers: a list of image files (repeats allowed: `frames.repeat`), each
// optionally resized to one size (`frames.resize`, bilinear with the reference model's resize
// rule), decoded ahead on a thread of their own (FrameDecoder) in the order the camera takes
// them; at most FrameDecoder::kAhead + 1 frames are held, so memory does not grow with the frame
// count. Copies share the decoder (one camera takes the frames). Tests may also hand over
// images already in memory.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "modules/common/gray_image.hpp"
#include "platform/frames/frame_decoder.hpp"

namespace orbvp {

class FrameSequence {
public:
    // Files: every file's header is read now (size, trailer), so a bad frame is refused before
    // the simulation; all must have one size unless `resize_width` x `resize_height` (> 0) is
    // given. Throws InputError naming the file. `cache_folder`: a FrameCache's ("" none).
    FrameSequence(std::vector<std::string> files, int resize_width = 0, int resize_height = 0,
                  const std::string& cache_folder = "");
    // In-memory frames (implicit: the test benches pass their vectors as they are).
    FrameSequence(std::vector<GrayImage> images);  // NOLINT(google-explicit-constructor)

    int size() const { return count_; }
    int width() const { return width_; }
    int height() const { return height_; }
    // Starts decoding from frame 0 (the camera does, when it is built).
    void prefetch() const;
    // Frame i, valid until the next call (the last one is kept: a run of repeats of one file is
    // one image). Throws InputError if the file no longer decodes.
    const GrayImage& frame(int i) const;
    // CPU seconds spent reading, decoding and resizing frames so far (on the decoding thread),
    // and the wall seconds frame() waited for it: what decoding cost the caller's thread.
    double decode_seconds() const;
    double decode_wait_seconds() const;

private:
    std::vector<std::string> files_;
    std::vector<GrayImage> images_;
    int count_ = 0, width_ = 0, height_ = 0;
    std::shared_ptr<FrameDecoder> decoder_;
    mutable int cached_ = -1;  // index into files_ of `current_`
    mutable std::shared_ptr<const GrayImage> current_;
};

}  // namespace orbvp
