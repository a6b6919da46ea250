#include "tlm/register.hpp"

#include <utility>

namespace orbvp {

const char* to_string(Access access) {
    switch (access) {
    case Access::ReadWrite: return "RW";
    case Access::ReadOnly: return "RO";
    case Access::WriteOnly: return "WO";
    case Access::Write1Clear: return "W1C";
    }
    return "?";
}

Register::Register(std::string name, std::uint32_t offset, std::uint32_t reset_value, Access access,
                   std::uint32_t write_mask)
    : name_(std::move(name)),
      offset_(offset),
      reset_(reset_value),
      access_(access),
      mask_(write_mask),
      value_(reset_value) {}

Register& Register::on_read(ReadCallback cb) {
    read_cb_ = std::move(cb);
    return *this;
}

Register& Register::on_write(WriteCallback cb) {
    write_cb_ = std::move(cb);
    return *this;
}

Register& Register::describe(std::string text) {
    description_ = std::move(text);
    return *this;
}

std::uint32_t Register::bus_read() { return read_cb_ ? read_cb_(value_) : value_; }

void Register::bus_write(std::uint32_t data) {
    const std::uint32_t old = value_;
    if (access_ == Access::Write1Clear) value_ = old & ~(data & mask_);  // writing 1 clears, writing 0 keeps
    else value_ = (old & ~mask_) | (data & mask_);                       // bits outside the mask keep their value
    if (write_cb_) write_cb_(old, value_);
}

}  // namespace orbvp
