// Decode-ahead for the camera's frames: a thread of its own reads and decodes the frame files
// (and resizes them) in the order the camera delivers them, at most kAhead frames ahead of the
// frame taken last, so decoding runs on another core beside the simulation and memory holds a
// few frames whatever the frame count. The pixels do not depend on the timing: frame i is the
// decode of file i, however early or late it was made. A frame asked for out of order (a camera
// overrun re-reads one) restarts the decoding there.
#pragma once
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "modules/common/gray_image.hpp"
#include "platform/frames/frame_cache.hpp"

namespace orbvp {

class FrameDecoder {
public:
    // At most this many frames decoded beyond the one taken last (queued or being decoded).
    static constexpr std::size_t kAhead = 2;

    // `files[i]` is frame i; each is resized to width x height when `resize` (bilinear, the
    // reference model's rule), and read from `cache` when it holds it (stored there otherwise).
    // Nothing is decoded before start() or take().
    FrameDecoder(std::vector<std::string> files, int width, int height, bool resize, FrameCache cache = FrameCache(""));
    ~FrameDecoder();  // stops the thread (it finishes the frame in hand) and joins it
    FrameDecoder(const FrameDecoder&) = delete;
    FrameDecoder& operator=(const FrameDecoder&) = delete;

    // Starts decoding at frame `first` (nothing when already started).
    void start(int first = 0);
    // Frame i, waiting for it when it is not decoded yet. The same file as the frame before it
    // (a repeat) is the same image, not decoded again. Rethrows the InputError of a file that
    // no longer decodes.
    std::shared_ptr<const GrayImage> take(int i);

    // CPU seconds the thread spent reading, decoding and resizing; wall seconds take() waited
    // for it (what decoding cost the caller); frames decoded.
    double decode_seconds() const;
    double wait_seconds() const;
    int decoded() const;

private:
    struct Item {
        int index;
        std::shared_ptr<const GrayImage> image;
        std::exception_ptr error;
    };
    void run();
    void start_locked(int first);  // start(), with the lock held
    void restart(int first);       // with the lock held

    const std::vector<std::string> files_;
    const int width_, height_;
    const bool resize_;
    const FrameCache cache_;
    mutable std::mutex m_;
    std::condition_variable changed_;
    std::deque<Item> ready_;
    int next_ = 0;             // the frame the thread decodes next
    int in_progress_ = -1;     // the frame it is decoding (-1: none)
    unsigned generation_ = 0;  // bumped by a restart: a decode begun before it is dropped
    bool started_ = false, stop_ = false;
    double decode_s_ = 0, wait_s_ = 0;
    int decoded_ = 0;
    std::thread thread_;
};

}  // namespace orbvp
