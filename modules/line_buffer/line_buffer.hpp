// The storage of a shifting line buffer (LB1: 31 lines, LB2: 7, LB3: 31) and of the window its
// register bank (RB1/RB2/RB3) sees: the last `rows` lines of a level, oldest first, each `width`
// pixels. The hardware shifts one line per step; here each line is stored twice in a ring of
// 2*rows, so the window is always contiguous (rows at stride `width`) and a shift copies one
// line, not the whole buffer. LineBufferModule wraps it as a TLM target.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

namespace orbvp {

class LineBuffer {
public:
    LineBuffer(int rows, int max_width)
        : rows_(rows), max_width_(max_width), store_(2 * std::size_t(rows) * max_width) {}

    void begin(int width) {
        width_ = width;
        head_ = 0;
        filled_ = 0;
    }
    void shift_in(const std::uint8_t* line) {
        std::memcpy(&store_[std::size_t(head_) * width_], line, width_);
        std::memcpy(&store_[std::size_t(head_ + rows_) * width_], line, width_);
        head_ = (head_ + 1) % rows_;
        if (filled_ < rows_) ++filled_;
    }
    bool full() const { return filled_ == rows_; }
    int filled() const { return filled_; }
    int rows() const { return rows_; }
    int width() const { return width_; }
    int max_width() const { return max_width_; }
    // Line i of the window, 0 = oldest; valid once full().
    const std::uint8_t* row(int i) const { return &store_[std::size_t(head_ + i) * width_]; }
    std::uint8_t* window() { return &store_[std::size_t(head_) * width_]; }

private:
    int rows_, max_width_, width_ = 0, head_ = 0, filled_ = 0;
    std::vector<std::uint8_t> store_;
};

}  // namespace orbvp
