// A line buffer and its register bank as a SystemC module (the paper's LB1/RB1, LB2/RB2,
// LB3/RB3): a TLM target on which a line write shifts one line in, the window is read through
// DMI (read-only, re-granted after every shift, so reading it costs no transaction), and a
// Control Unit holds it (HOLD) while a downstream block works on the window. Its activity
// (lines shifted, bytes, window reads, holds) feeds the report and the energy model; its size
// (rows x max width) is its cost (line_buffer_cost.*). See line_buffer_map.hpp for the map.
#pragma once
#include <cstdint>
#include <functional>
#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include "modules/line_buffer/line_buffer.hpp"
#include "modules/line_buffer/line_buffer_map.hpp"
#include "tlm/activity_counters.hpp"
#include "tlm/register_bank.hpp"

namespace orbvp {

class LineBufferModule : public sc_core::sc_module {
public:
    tlm_utils::multi_passthrough_target_socket<LineBufferModule> port;

    LineBufferModule(sc_core::sc_module_name name, int rows, int max_width, sc_core::sc_time clock_period);

    int rows() const { return store_.rows(); }
    int max_width() const { return store_.max_width(); }
    bool held() const { return hold_->get() & 1u; }
    const ActivityCounters& activity() const { return activity_; }
    const RegisterBank& bank() const { return bank_; }
    const LineBuffer& contents() const { return store_; }  // for inspection (tests); blocks use the socket
    // Called at each shift with the level line and its absolute time, and at each HOLD change
    // with the new state and its time (a trace recorder); unset, each costs a test.
    void on_shift(std::function<void(int, const sc_core::sc_time&)> f) { shift_observer_ = std::move(f); }
    void on_hold_change(std::function<void(bool, const sc_core::sc_time&)> f) { hold_observer_ = std::move(f); }

private:
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    bool get_direct_mem_ptr(int id, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
    void shift(tlm::tlm_generic_payload& gp, std::uint64_t line);
    void read_window(tlm::tlm_generic_payload& gp, std::uint64_t offset);
    void on_hold(std::uint32_t old_value, std::uint32_t value);
    void invalidate_window();

    LineBuffer store_;
    RegisterBank bank_;
    Register *hold_, *last_line_, *valid_lines_;  // the registers a shift reads and sets, found once
    sc_core::sc_time period_, access_time_, held_since_;
    ActivityCounters activity_;
    std::size_t ev_shifts_, ev_bytes_, ev_window_reads_, ev_holds_, ev_hold_cycles_;
    std::function<void(int, const sc_core::sc_time&)> shift_observer_;
    std::function<void(bool, const sc_core::sc_time&)> hold_observer_;
};

}  // namespace orbvp
