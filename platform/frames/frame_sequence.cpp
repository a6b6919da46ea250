#include "platform/frames/frame_sequence.hpp"

#include <set>

#include "modules/common/image_io.hpp"
#include "platform/host/input_error.hpp"

namespace orbvp {

FrameSequence::FrameSequence(std::vector<std::string> files, int resize_width, int resize_height,
                             const std::string& cache_folder)
    : files_(std::move(files)), count_(int(files_.size())) {
    const bool resize = resize_width > 0 && resize_height > 0;
    if (resize) {
        width_ = resize_width;
        height_ = resize_height;
    }
    ImageHeader first;
    std::set<std::string> checked;  // a repeated file once
    for (std::size_t i = 0; i < files_.size(); ++i) {
        if (!checked.insert(files_[i]).second) continue;
        const ImageHeader h = read_image_header(files_[i]);
        if (i == 0) first = h;
        if (!resize && (h.width != first.width || h.height != first.height))
            throw InputError(files_[i] + ": every frame of a scenario must have the size of the first (" +
                             std::to_string(first.width) + "x" + std::to_string(first.height) +
                             "), or give frames.resize");
    }
    if (!resize) {
        width_ = first.width;
        height_ = first.height;
    }
    decoder_ = std::make_shared<FrameDecoder>(files_, width_, height_, resize, FrameCache(cache_folder));
}

FrameSequence::FrameSequence(std::vector<GrayImage> images) : images_(std::move(images)), count_(int(images_.size())) {
    if (!images_.empty()) {
        width_ = images_.front().width;
        height_ = images_.front().height;
    }
}

void FrameSequence::prefetch() const {
    if (decoder_) decoder_->start(0);
}

const GrayImage& FrameSequence::frame(int i) const {
    if (!images_.empty()) return images_.at(std::size_t(i));
    const std::size_t f = std::size_t(i);
    if (cached_ < 0 || files_.at(f) != files_[std::size_t(cached_)]) current_ = decoder_->take(i);
    cached_ = i;
    return *current_;
}

double FrameSequence::decode_seconds() const { return decoder_ ? decoder_->decode_seconds() : 0.0; }
double FrameSequence::decode_wait_seconds() const { return decoder_ ? decoder_->wait_seconds() : 0.0; }

}  // namespace orbvp
