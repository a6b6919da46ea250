#include "platform/frames/frame_decoder.hpp"

#include <chrono>
#include <ctime>

#include "modules/resize/resize_kernel.hpp"
#include "modules/common/image_io.hpp"

namespace orbvp {
namespace {

// The decoding thread's own CPU time: its wall time would count the time it waited for a core
// (the simulation, gnuplot and other processes share them).
double thread_cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

FrameDecoder::FrameDecoder(std::vector<std::string> files, int width, int height, bool resize, FrameCache cache)
    : files_(std::move(files)), width_(width), height_(height), resize_(resize), cache_(std::move(cache)) {}

FrameDecoder::~FrameDecoder() {
    {
        std::lock_guard<std::mutex> lock(m_);
        stop_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void FrameDecoder::start(int first) {
    std::lock_guard<std::mutex> lock(m_);
    start_locked(first);
}

void FrameDecoder::start_locked(int first) {
    if (started_) return;
    started_ = true;
    next_ = first;
    thread_ = std::thread(&FrameDecoder::run, this);
}

void FrameDecoder::restart(int first) {
    ready_.clear();
    next_ = first;
    ++generation_;
    changed_.notify_all();
}

void FrameDecoder::run() {
    std::shared_ptr<const GrayImage> last;  // the frame made last, for a repeat of its file
    int last_index = -1;
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
        changed_.wait(lock, [&] { return stop_ || (ready_.size() < kAhead && next_ < int(files_.size())); });
        if (stop_) return;
        const int i = next_++;
        const unsigned generation = generation_;
        Item item{i, nullptr, nullptr};
        if (last && files_[std::size_t(i)] == files_[std::size_t(last_index)]) {
            item.image = last;  // the same file: the same pixels
        } else {
            in_progress_ = i;
            last.reset();  // no longer needed: a frame no one else holds is freed before the next is made
            lock.unlock();
            const double t0 = thread_cpu_s();
            try {
                const std::string& file = files_[std::size_t(i)];
                const int w = resize_ ? width_ : 0, h = resize_ ? height_ : 0;
                std::optional<GrayImage> cached = cache_.load(file, w, h);
                if (!cached) {
                    cached = load_gray_image(file);
                    if (resize_ && (cached->width != width_ || cached->height != height_))
                        cached = BilinearResizer(cached->width, cached->height, width_, height_,
                                                 ResizeRule::LinearExact, 1.0)
                                     .resize(*cached);
                    cache_.store(file, w, h, *cached);
                }
                item.image = std::make_shared<const GrayImage>(std::move(*cached));
            } catch (...) {
                item.error = std::current_exception();
            }
            const double s = thread_cpu_s() - t0;
            lock.lock();
            in_progress_ = -1;
            decode_s_ += s;
            ++decoded_;
        }
        if (generation != generation_) continue;  // restarted meanwhile: not the frame wanted now
        last = item.image;
        last_index = i;
        ready_.push_back(std::move(item));
        changed_.notify_all();
    }
}

std::shared_ptr<const GrayImage> FrameDecoder::take(int i) {
    (void)files_.at(std::size_t(i));
    std::unique_lock<std::mutex> lock(m_);
    start_locked(i);
    // Frames the thread will deliver before i (queued, being decoded, next) come first; a frame
    // behind them, or beyond the next one, restarts it at i.
    const int lowest = !ready_.empty() ? ready_.front().index : in_progress_ >= 0 ? in_progress_ : next_;
    if (i < lowest || i > next_) restart(i);
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
        while (!ready_.empty() && ready_.front().index < i) {  // skipped: frees a place for the thread
            ready_.pop_front();
            changed_.notify_all();
        }
        if (!ready_.empty()) break;
        changed_.wait(lock);
    }
    wait_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Item item = std::move(ready_.front());
    ready_.pop_front();
    changed_.notify_all();
    if (item.error) std::rethrow_exception(item.error);
    return item.image;
}

double FrameDecoder::decode_seconds() const {
    std::lock_guard<std::mutex> lock(m_);
    return decode_s_;
}

double FrameDecoder::wait_seconds() const {
    std::lock_guard<std::mutex> lock(m_);
    return wait_s_;
}

int FrameDecoder::decoded() const {
    std::lock_guard<std::mutex> lock(m_);
    return decoded_;
}

}  // namespace orbvp
