// The initiator side of a line buffer, for the blocks that fill, read and hold one: line
// writes, register accesses and the window through DMI (the pointer is cached until the buffer
// invalidates it at its next shift). The socket may stay unbound when the configuration has no
// such buffer (descriptor.buffering = whole_image has no LB3).
#pragma once
#include <cstdint>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "modules/line_buffer/line_buffer_map.hpp"

namespace orbvp {

class LineBufferPort {
public:
    tlm_utils::simple_initiator_socket_optional<LineBufferPort> socket;

    explicit LineBufferPort(const char* name);
    LineBufferPort(const LineBufferPort&) = delete;
    LineBufferPort& operator=(const LineBufferPort&) = delete;

    bool bound() const { return socket.size() > 0; }
    // Each is one transaction at `delay` past SystemC time; false on an error response.
    bool begin(int width, const sc_core::sc_time& delay = sc_core::SC_ZERO_TIME);
    bool shift_in(int line, const std::uint8_t* data, int width, const sc_core::sc_time& delay = sc_core::SC_ZERO_TIME);
    bool hold(bool on, const sc_core::sc_time& delay = sc_core::SC_ZERO_TIME);
    bool read_register(std::uint32_t offset, std::uint32_t& value);
    // LAST_LINE and VALID_LINES, read by transaction once per window and kept with its DMI
    // pointer: only a shift or a new level changes them, and the buffer withdraws the window's
    // DMI at each, which drops them too.
    bool status(std::uint32_t& last_line, std::uint32_t& valid_lines);
    // Line 0 (the oldest) of the window, lines at stride `width`; nullptr if DMI is refused.
    const std::uint8_t* window();

private:
    bool transport(tlm::tlm_command command, std::uint64_t address, void* data, unsigned length,
                   const sc_core::sc_time& delay);
    void invalidate(sc_dt::uint64 start, sc_dt::uint64 end);

    tlm::tlm_generic_payload gp_;  // reused: a payload's construction allocates
    const std::uint8_t* window_ = nullptr;
    bool status_known_ = false;
    std::uint32_t last_line_ = 0, valid_lines_ = 0;
};

}  // namespace orbvp
