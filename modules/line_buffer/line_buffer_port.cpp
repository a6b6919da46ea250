#include "modules/line_buffer/line_buffer_port.hpp"

#include "tlm/payload.hpp"

namespace orbvp {

namespace map = line_buffer_map;

LineBufferPort::LineBufferPort(const char* name) : socket(name) {
    socket.register_invalidate_direct_mem_ptr(this, &LineBufferPort::invalidate);
}

void LineBufferPort::invalidate(sc_dt::uint64 start, sc_dt::uint64 end) {
    if (start <= map::kWindow && end >= map::kWindow) {
        window_ = nullptr;
        status_known_ = false;
    }
}

bool LineBufferPort::transport(tlm::tlm_command command, std::uint64_t address, void* data, unsigned length,
                               const sc_core::sc_time& delay) {
    prepare_payload(gp_, command, address, data, length);
    sc_core::sc_time d = delay;
    socket->b_transport(gp_, d);
    return gp_.is_response_ok();
}

bool LineBufferPort::begin(int width, const sc_core::sc_time& delay) {
    std::uint32_t w = std::uint32_t(width);
    return transport(tlm::TLM_WRITE_COMMAND, map::kRegisters + map::WIDTH, &w, 4, delay);
}

bool LineBufferPort::shift_in(int line, const std::uint8_t* data, int width, const sc_core::sc_time& delay) {
    return transport(tlm::TLM_WRITE_COMMAND, map::kShift + std::uint64_t(line), const_cast<std::uint8_t*>(data),
                     unsigned(width), delay);
}

bool LineBufferPort::hold(bool on, const sc_core::sc_time& delay) {
    std::uint32_t v = on ? 1u : 0u;
    return transport(tlm::TLM_WRITE_COMMAND, map::kRegisters + map::HOLD, &v, 4, delay);
}

bool LineBufferPort::read_register(std::uint32_t offset, std::uint32_t& value) {
    return transport(tlm::TLM_READ_COMMAND, map::kRegisters + offset, &value, 4, sc_core::SC_ZERO_TIME);
}

bool LineBufferPort::status(std::uint32_t& last_line, std::uint32_t& valid_lines) {
    if (!status_known_) {
        if (!read_register(map::LAST_LINE, last_line_) || !read_register(map::VALID_LINES, valid_lines_)) return false;
        status_known_ = true;
    }
    last_line = last_line_;
    valid_lines = valid_lines_;
    return true;
}

const std::uint8_t* LineBufferPort::window() {
    if (window_) return window_;
    tlm::tlm_dmi dmi;
    prepare_payload(gp_, tlm::TLM_READ_COMMAND, map::kWindow, nullptr, 0);
    if (socket->get_direct_mem_ptr(gp_, dmi) && dmi.is_read_allowed() && dmi.get_start_address() == map::kWindow)
        window_ = dmi.get_dmi_ptr();
    return window_;
}

}  // namespace orbvp
