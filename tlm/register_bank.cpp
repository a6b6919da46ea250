#include "tlm/register_bank.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "tlm/hex.hpp"

namespace orbvp {
namespace {

// Registers are little-endian on the bus (ARM), independent of the host.
std::uint32_t load_le(const unsigned char* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

void store_le(unsigned char* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}

}  // namespace

RegisterBank::RegisterBank(std::string name, sc_core::sc_time clock_period, unsigned read_latency_cycles,
                           unsigned write_latency_cycles)
    : name_(std::move(name)),
      period_(clock_period),
      read_cycles_(read_latency_cycles),
      write_cycles_(write_latency_cycles) {}

Register& RegisterBank::add(const std::string& name, std::uint32_t offset, std::uint32_t reset_value, Access access,
                            std::uint32_t write_mask) {
    if (offset % 4 != 0)
        throw std::invalid_argument("register bank '" + name_ + "': register " + name + " at offset " + hex(offset) +
                                    " is not 4-byte aligned");
    for (const auto& r : regs_) {
        if (r->offset() == offset)
            throw std::invalid_argument("register bank '" + name_ + "': register " + name + " at offset " +
                                        hex(offset) + " overlaps register " + r->name());
        if (r->name() == name)
            throw std::invalid_argument("register bank '" + name_ + "': register name " + name + " declared twice");
    }
    regs_.push_back(std::make_unique<Register>(name, offset, reset_value, access, write_mask));
    if (by_word_.size() <= offset / 4) by_word_.resize(offset / 4 + 1, nullptr);
    by_word_[offset / 4] = regs_.back().get();
    return *regs_.back();
}

void RegisterBank::set_latency(unsigned read_cycles, unsigned write_cycles) {
    read_cycles_ = read_cycles;
    write_cycles_ = write_cycles;
}

void RegisterBank::reject(tlm::tlm_generic_payload& gp, tlm::tlm_response_status status, const std::string& why) {
    ++errors_;
    last_error_ = "register bank '" + name_ + "': " + why + " (" +
                  (gp.is_read()    ? "read"
                   : gp.is_write() ? "write"
                                   : "ignore") +
                  " at offset " + hex(gp.get_address()) + ", length " + std::to_string(gp.get_data_length()) + ")";
    if (warn_) SC_REPORT_WARNING("orbvp/register_bank", last_error_.c_str());
    gp.set_response_status(status);
}

void RegisterBank::transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    gp.set_dmi_allowed(false);  // registers have side effects: never DMI
    const bool is_write = gp.is_write();
    // Time passes whether or not the access succeeds: the bus handshake still happens.
    delay += period_ * double(is_write ? write_cycles_ : read_cycles_);

    if (gp.get_byte_enable_ptr() != nullptr)
        return reject(gp, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE, "byte enables are not supported");
    const std::uint64_t addr = gp.get_address();
    if (gp.get_data_length() != 4 || gp.get_streaming_width() != 4 || addr % 4 != 0)
        return reject(gp, tlm::TLM_BURST_ERROR_RESPONSE, "only aligned 32-bit single accesses are supported");
    Register* reg = addr <= 0xFFFFFFFFu ? at_offset(static_cast<std::uint32_t>(addr)) : nullptr;
    if (reg == nullptr) return reject(gp, tlm::TLM_ADDRESS_ERROR_RESPONSE, "reserved offset");
    if (gp.is_read()) {
        if (!reg->readable())
            return reject(gp, tlm::TLM_COMMAND_ERROR_RESPONSE, "read of write-only register " + reg->name());
        store_le(gp.get_data_ptr(), reg->bus_read());
    } else if (is_write) {
        if (!reg->writable())
            return reject(gp, tlm::TLM_COMMAND_ERROR_RESPONSE, "write to read-only register " + reg->name());
        reg->bus_write(load_le(gp.get_data_ptr()));
    }
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned RegisterBank::transport_dbg(tlm::tlm_generic_payload& gp) {
    const std::uint64_t addr = gp.get_address();
    if (gp.get_data_length() < 4 || addr % 4 != 0 || addr > 0xFFFFFFFFu) return 0;
    Register* reg = at_offset(static_cast<std::uint32_t>(addr));
    if (reg == nullptr) return 0;
    if (gp.is_read()) store_le(gp.get_data_ptr(), reg->get());
    else if (gp.is_write()) reg->set(load_le(gp.get_data_ptr()));
    return 4;
}

std::uint32_t RegisterBank::read(std::uint32_t offset) const {
    if (offset % 4 == 0 && offset / 4 < by_word_.size() && by_word_[offset / 4]) return by_word_[offset / 4]->get();
    throw std::out_of_range("register bank '" + name_ + "': no register at offset " + hex(offset));
}

void RegisterBank::write(std::uint32_t offset, std::uint32_t value) {
    Register* reg = at_offset(offset);
    if (reg == nullptr) throw std::out_of_range("register bank '" + name_ + "': no register at offset " + hex(offset));
    reg->set(value);
}

void RegisterBank::reset() {
    for (auto& r : regs_) r->reset();
}

Register* RegisterBank::find(const std::string& name) {
    for (auto& r : regs_)
        if (r->name() == name) return r.get();
    return nullptr;
}

const Register* RegisterBank::find(const std::string& name) const {
    return const_cast<RegisterBank*>(this)->find(name);
}

Register* RegisterBank::at_offset(std::uint32_t offset) {
    return offset % 4 == 0 && offset / 4 < by_word_.size() ? by_word_[offset / 4] : nullptr;
}

std::vector<const Register*> RegisterBank::registers() const {
    std::vector<const Register*> out;
    for (const auto& r : regs_) out.push_back(r.get());
    std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->offset() < b->offset(); });
    return out;
}

nlohmann::json RegisterBank::to_json() const {
    nlohmann::json table = nlohmann::json::array();
    for (const Register* r : registers())
        table.push_back({{"name", r->name()},
                         {"offset", hex(r->offset())},
                         {"reset", hex(r->reset_value())},
                         {"access", to_string(r->access())},
                         {"write_mask", hex(r->write_mask())},
                         {"description", r->description()}});
    return {{"bank", name_}, {"registers", table}};
}

}  // namespace orbvp
