#include "modules/line_buffer/line_buffer_module.hpp"

#include <cstring>
#include <string>

#include "tlm/clock.hpp"

namespace orbvp {

namespace map = line_buffer_map;

LineBufferModule::LineBufferModule(sc_core::sc_module_name name, int rows, int max_width, sc_core::sc_time clock_period)
    : sc_core::sc_module(name),
      port("port"),
      store_(rows, max_width),
      bank_(std::string(name) + ".regs", clock_period, 0, 0),
      period_(clock_period) {
    port.register_b_transport(this, &LineBufferModule::b_transport);
    port.register_get_direct_mem_ptr(this, &LineBufferModule::get_direct_mem_ptr);
    port.register_transport_dbg(this, &LineBufferModule::transport_dbg);
    // The control handshake is wires beside the data path: its registers answer without latency.
    bank_.set_warn_on_error(false);
    bank_.add("ROWS", map::ROWS, std::uint32_t(rows), Access::ReadOnly).describe("lines the buffer holds");
    bank_.add("MAX_WIDTH", map::MAX_WIDTH, std::uint32_t(max_width), Access::ReadOnly).describe("widest line it holds");
    bank_.add("WIDTH", map::WIDTH, 0)
        .describe("width of the level's lines; a write starts a level")
        .on_write([this](std::uint32_t, std::uint32_t w) {
            store_.begin(int(w));
            last_line_->set(map::kNoLine);
            valid_lines_->set(0);
            invalidate_window();
        });
    hold_ = &bank_.add("HOLD", map::HOLD, 0, Access::ReadWrite, 0x1)
                 .describe("bit0: hold the buffer (shifts refused) while a block works on the window")
                 .on_write([this](std::uint32_t old_value, std::uint32_t value) { on_hold(old_value, value); });
    last_line_ =
        &bank_.add("LAST_LINE", map::LAST_LINE, map::kNoLine, Access::ReadOnly).describe("level line shifted in last");
    valid_lines_ =
        &bank_.add("VALID_LINES", map::VALID_LINES, 0, Access::ReadOnly).describe("window lines filled so far");
    ev_shifts_ = activity_.declare("shifts");
    ev_bytes_ = activity_.declare("bytes");
    ev_window_reads_ = activity_.declare("window_reads");
    ev_holds_ = activity_.declare("holds");
    ev_hold_cycles_ = activity_.declare("hold_cycles");
}

void LineBufferModule::on_hold(std::uint32_t old_value, std::uint32_t value) {
    if ((old_value & 1u) == (value & 1u)) return;
    if (hold_observer_) hold_observer_(value & 1u, access_time_);
    if (value & 1u) {
        held_since_ = access_time_;
        activity_.add(ev_holds_);
    } else if (access_time_ > held_since_) {
        activity_.add(ev_hold_cycles_, to_cycles(access_time_ - held_since_, period_));
    }
}

void LineBufferModule::invalidate_window() {
    for (unsigned i = 0; i < port.size(); ++i)
        port[i]->invalidate_direct_mem_ptr(map::kWindow, map::kWindow + map::kRegionSize - 1);
}

void LineBufferModule::b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    // The data path streams a line in as it arrives and the window is wired to the register
    // bank: neither adds cycles to what the writer and the reader already count.
    if (gp.get_byte_enable_ptr()) return gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    access_time_ = sc_core::sc_time_stamp() + delay;
    const std::uint64_t a = gp.get_address();
    if (a >= map::kShift && a < map::kShift + map::kRegionSize) return shift(gp, a - map::kShift);
    if (a >= map::kWindow && a < map::kWindow + map::kRegionSize) return read_window(gp, a - map::kWindow);
    if (gp.is_write() && a == map::WIDTH && gp.get_data_length() == 4) {
        std::uint32_t w;
        std::memcpy(&w, gp.get_data_ptr(), 4);
        if (w < 1 || int(w) > store_.max_width()) return gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    }
    bank_.transport(gp, delay);
}

void LineBufferModule::shift(tlm::tlm_generic_payload& gp, std::uint64_t line) {
    if (!gp.is_write() || held() || store_.width() == 0) return gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    if (gp.get_data_length() != unsigned(store_.width())) return gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    if (line >= map::kNoLine) return gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    store_.shift_in(gp.get_data_ptr());
    last_line_->set(std::uint32_t(line));
    valid_lines_->set(std::uint32_t(store_.filled()));
    activity_.add(ev_shifts_);
    activity_.add(ev_bytes_, std::uint64_t(store_.width()));
    if (shift_observer_) shift_observer_(int(line), access_time_);
    invalidate_window();  // the window moved by a line
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

void LineBufferModule::read_window(tlm::tlm_generic_payload& gp, std::uint64_t offset) {
    const std::uint64_t size = std::uint64_t(store_.rows()) * store_.width(), len = gp.get_data_length();
    if (!gp.is_read()) return gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    if (len == 0 || offset >= size || len > size - offset)
        return gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    std::memcpy(gp.get_data_ptr(), store_.window() + offset, len);
    activity_.add(ev_window_reads_);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

bool LineBufferModule::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    const std::uint64_t size = std::uint64_t(store_.rows()) * store_.width(), a = gp.get_address();
    dmi.allow_none();
    if (gp.is_write() || size == 0 || a < map::kWindow || a >= map::kWindow + size) {
        // Only the window is direct memory; say which range the refusal covers.
        dmi.set_start_address(a);
        dmi.set_end_address(a);
        return false;
    }
    dmi.set_dmi_ptr(store_.window());
    dmi.set_start_address(map::kWindow);
    dmi.set_end_address(map::kWindow + size - 1);
    dmi.allow_read();
    dmi.set_read_latency(sc_core::SC_ZERO_TIME);
    activity_.add(ev_window_reads_);  // a grant serves the reader until the next shift
    return true;
}

unsigned LineBufferModule::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    const std::uint64_t a = gp.get_address();
    if (a >= map::kWindow && a < map::kWindow + map::kRegionSize && gp.is_read()) {
        const std::uint64_t size = std::uint64_t(store_.rows()) * store_.width(), off = a - map::kWindow;
        if (off >= size) return 0;
        const unsigned n = unsigned(std::min<std::uint64_t>(gp.get_data_length(), size - off));
        std::memcpy(gp.get_data_ptr(), store_.window() + off, n);
        return n;
    }
    return a < map::kRegionSize ? bank_.transport_dbg(gp) : 0;
}

}  // namespace orbvp
