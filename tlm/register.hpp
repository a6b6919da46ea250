#pragma once
// One 32-bit memory-mapped register: declared once (name, offset, reset value, access policy,
// write mask) so that the model, the bus decoder and the generated register map agree.

#include <cstdint>
#include <functional>
#include <string>

namespace orbvp {

enum class Access { ReadWrite, ReadOnly, WriteOnly, Write1Clear };

const char* to_string(Access access);

class Register {
public:
    // Called on a bus read with the stored value; returns what the bus sees (lets a model
    // compute live values such as counters, or implement read side effects).
    using ReadCallback = std::function<std::uint32_t(std::uint32_t stored)>;
    // Called after a bus write was applied (mask and W1C already resolved).
    using WriteCallback = std::function<void(std::uint32_t old_value, std::uint32_t new_value)>;

    Register(std::string name, std::uint32_t offset, std::uint32_t reset_value, Access access = Access::ReadWrite,
             std::uint32_t write_mask = 0xFFFFFFFFu);

    Register(const Register&) = delete;  // the bank and callbacks hold references
    Register& operator=(const Register&) = delete;

    // Fluent configuration, used right after RegisterBank::add().
    Register& on_read(ReadCallback cb);
    Register& on_write(WriteCallback cb);
    Register& describe(std::string text);

    const std::string& name() const { return name_; }
    std::uint32_t offset() const { return offset_; }
    std::uint32_t reset_value() const { return reset_; }
    Access access() const { return access_; }
    std::uint32_t write_mask() const { return mask_; }
    const std::string& description() const { return description_; }

    // Model side: raw value, no policy, no callbacks (hardware sets status bits this way).
    std::uint32_t get() const { return value_; }
    void set(std::uint32_t value) { value_ = value; }
    void reset() { value_ = reset_; }

    // Bus side: apply policy, mask and callbacks. The caller (RegisterBank) has already
    // rejected accesses the policy forbids.
    std::uint32_t bus_read();
    void bus_write(std::uint32_t data);

    bool readable() const { return access_ != Access::WriteOnly; }
    bool writable() const { return access_ != Access::ReadOnly; }

private:
    std::string name_;
    std::uint32_t offset_;
    std::uint32_t reset_;
    Access access_;
    std::uint32_t mask_;
    std::uint32_t value_;
    std::string description_;
    ReadCallback read_cb_;
    WriteCallback write_cb_;
};

}  // namespace orbvp
