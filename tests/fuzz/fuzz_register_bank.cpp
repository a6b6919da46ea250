// Fuzz target: the register bank's bus side (RegisterBank::transport), which every register
// file of the platform (accelerator, camera) answers the bus with. The input is a sequence of
// transactions, 12 bytes each: command, data length (0..16), streaming width, byte-enable
// length (0 = none), address (LE u32), data (LE u32). Each payload's buffers are exactly as
// long as it says, so the memory checker sees any access beyond them. Checked after each:
// a response is given; OK only for an aligned single 32-bit access without byte enables to a
// declared register in a direction its policy allows, and always for those; read-only
// registers never change; masks and write-1-to-clear hold.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "tlm/register_bank.hpp"

namespace {

using orbvp::Access;

struct Bank {
    orbvp::RegisterBank bank{"fuzz", sc_core::sc_time(5, sc_core::SC_NS)};
    std::uint32_t counter = 0;
    Bank() {
        bank.set_warn_on_error(false);
        bank.add("RW", 0x0, 0, Access::ReadWrite, 0x00FF00FFu);
        bank.add("RO", 0x4, 0x4F524231u, Access::ReadOnly);
        bank.add("WO", 0x8, 0, Access::WriteOnly);
        bank.add("W1C", 0xC, 0xEu, Access::Write1Clear, 0xEu);
        bank.add("LIVE", 0x100, 0, Access::ReadOnly).on_read([this](std::uint32_t) { return ++counter; });
    }
};

bool allowed(std::uint64_t address, bool write) {
    switch (address) {
    case 0x0: return true;
    case 0x4: return !write;
    case 0x8: return write;
    case 0xC: return true;
    case 0x100: return !write;
    default: return false;
    }
}

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | p[1] << 8 | p[2] << 16 | std::uint32_t(p[3]) << 24;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bank b;
    for (std::size_t at = 0; at + 12 <= size; at += 12) {
        const std::uint8_t* t = data + at;
        const auto cmd = tlm::tlm_command(t[0] % 3);
        const unsigned length = t[1] % 17, width = t[2] % 17, be_length = t[3] % 9;
        const std::uint64_t address = le32(t + 4);
        std::vector<std::uint8_t> buffer(length), enables(be_length, 0xFF);
        if (length) std::memcpy(buffer.data(), t + 8, std::min(4u, length));  // memcpy to a null pointer is undefined
        const std::uint32_t rw_before = b.bank.read(0x0), w1c_before = b.bank.read(0xC);

        tlm::tlm_generic_payload gp;
        gp.set_command(cmd);
        gp.set_address(address);
        gp.set_data_ptr(length ? buffer.data() : nullptr);
        gp.set_data_length(length);
        gp.set_streaming_width(width);
        gp.set_byte_enable_ptr(be_length ? enables.data() : nullptr);
        gp.set_byte_enable_length(be_length);
        gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        b.bank.transport(gp, delay);

        const bool single = length == 4 && width == 4 && be_length == 0 && address % 4 == 0;
        const bool write = cmd == tlm::TLM_WRITE_COMMAND;
        const bool declared = allowed(address, false) || allowed(address, true);
        const bool should_pass = single && declared && (cmd == tlm::TLM_IGNORE_COMMAND || allowed(address, write));
        if (gp.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE) std::abort();
        if (gp.is_response_ok() != should_pass) std::abort();
        if (b.bank.read(0x4) != 0x4F524231u) std::abort();
        if (gp.is_response_ok() && write) {
            const std::uint32_t v = le32(buffer.data());
            if (address == 0x0 && b.bank.read(0x0) != ((rw_before & ~0x00FF00FFu) | (v & 0x00FF00FFu))) std::abort();
            if (address == 0xC && b.bank.read(0xC) != (w1c_before & ~(v & 0xEu))) std::abort();
        }
        if (delay == sc_core::SC_ZERO_TIME) std::abort();  // the bus handshake always takes time
    }
    return 0;
}
