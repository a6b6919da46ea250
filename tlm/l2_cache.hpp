// The ARM's L2 cache as the accelerator's output target (output.path=l2): a coherent TLM
// target with two ports. The accelerator's DMA writes its records through `acp`, the
// accelerator coherency port (64-bit AXI into the snoop control unit, Zynq-7000 TRM UG585
// section 3.5.1), and each write allocates its lines in the L2; the core looks its reads up
// through `cpu` and gets the lines the L2 holds at L2 speed (b_transport or DMI), a miss answers
// TLM_ADDRESS_ERROR_RESPONSE and the core goes to memory over the bus. The L2 covers the
// window [base, base + size) of DDR addresses (the output buffer); lines are never evicted (the
// SoC refuses an output buffer larger than the L2), so a line written through the ACP is what
// every later read sees: coherent without cache maintenance, as the ACP is.
#pragma once
#include <cstdint>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>
#include <vector>

#include "tlm/activity_counters.hpp"
#include "tlm/at_target.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

struct L2Params {
    unsigned size_kb;
    unsigned line_bytes;
    unsigned acp_bytes = 8;   // ACP data width
    double acp_latency_ns;    // ACP request to the line written in L2
    double read_ns_per_line;  // the core streaming lines that hit in L2

    L2Params() { params().set_defaults(*this); }
    static const ParamTable<L2Params>& params();
    std::uint64_t size_bytes() const { return std::uint64_t(size_kb) << 10; }
};

class L2Cache : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket_optional<L2Cache> acp;  // the accelerator's writes (unbound without output.path=l2)
    tlm_utils::simple_target_socket<L2Cache> cpu;           // the core's look-ups

    // acp_period: the ACP's clock (the fabric clock the accelerator's bus port runs at).
    L2Cache(sc_core::sc_module_name name, std::uint64_t base, const L2Params& params, sc_core::sc_time acp_period);

    std::uint64_t base() const { return base_; }
    std::uint64_t size() const { return data_.size(); }
    std::uint64_t lines_held() const;
    const ActivityCounters& activity() const { return activity_; }  // acp_writes, acp_bytes, cpu_hits, cpu_misses
    // A core's read of `length` bytes through the DMI pointer the L2 granted: DMI bypasses the
    // target, so the core reports it, and it counts the hits a transaction would.
    void dmi_read(std::uint64_t length) { activity_.add(ev_hits_, lines_of(length)); }

private:
    void acp_b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    tlm::tlm_sync_enum acp_nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase, sc_core::sc_time& t);
    void cpu_b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    bool cpu_get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    unsigned cpu_transport_dbg(tlm::tlm_generic_payload& gp);
    // An ACP write arriving at `arrival`: data into the lines, returns when it is done.
    sc_core::sc_time write(tlm::tlm_generic_payload& gp, const sc_core::sc_time& arrival);
    // Offset into the window of [address, address + length) if every line of it is held, else -1.
    std::int64_t held(std::uint64_t address, std::uint64_t length) const;
    std::uint64_t lines_of(std::uint64_t length) const {
        return (length + params_.line_bytes - 1) / params_.line_bytes;
    }

    std::uint64_t base_;
    L2Params params_;
    sc_core::sc_time acp_period_, acp_free_;
    std::vector<std::uint8_t> data_;
    std::vector<bool> valid_;  // per line
    ActivityCounters activity_;
    std::size_t ev_writes_, ev_bytes_, ev_hits_, ev_misses_;
    AtTarget at_;
};

}  // namespace orbvp
