// The DDR's own timing: an open-row model of one rank of SDRAM behind its controller, in
// nanoseconds (independent of any bus or accelerator clock). Each bank keeps its last row open;
// an access to that row is a row hit (column command only), to a closed bank an activate
// (tRCD), to another row a precharge + activate (tRP + tRCD). Data then follows the CAS latency
// (CL for reads, CWL for writes) and occupies the shared data bus for whole BL8 bursts at the
// data rate. Requests are pipelined: a bank's activate overlaps another bank's data, and a
// stream of row hits reaches the data bus's bandwidth.
//
// Left out on purpose (each costs a few percent of bandwidth at most): refresh (tRFC every
// tREFI), read/write turnaround (tWTR, tRTW), tRAS/tRC/tFAW windows, and command-bus conflicts.
#pragma once
#include <cstdint>
#include <string>
#include <systemc>
#include <vector>

#include "tlm/config/param_table.hpp"

namespace orbvp {

struct DdrTimingParams {
    double data_rate_mts;  // transfers per second per data pin, in millions
    unsigned width_bytes;  // data bus width
    double t_rcd_ns;       // activate to column command
    double t_rp_ns;        // precharge (closing the open row)
    double t_cl_ns;        // read CAS latency
    double t_cwl_ns;       // write CAS latency
    unsigned banks;
    std::uint64_t row_bytes;    // one row (page) across the rank's chips
    double controller_ns;       // controller + PHY pipeline, each way counted once
    unsigned burst_length = 8;  // DDR3: BL8

    DdrTimingParams() { params().set_defaults(*this); }
    static const ParamTable<DdrTimingParams>& params();
    // Empty when consistent, else what is wrong (banks and row size powers of two, a row at
    // least one burst, positive times and rates).
    std::string inconsistency() const;
};

struct DdrStats {
    std::uint64_t row_hits = 0, row_empty = 0, row_conflicts = 0;  // per row segment accessed
    sc_core::sc_time data_busy = sc_core::SC_ZERO_TIME;            // data bus occupied
};

class DdrTiming {
public:
    explicit DdrTiming(const DdrTimingParams& p);  // throws std::invalid_argument if inconsistent

    // An access of `len` bytes at `address` reaching the controller at `arrival` (in the order
    // calls are made); returns the time its last data beat is on the bus.
    sc_core::sc_time access(std::uint64_t address, std::uint64_t len, bool write, const sc_core::sc_time& arrival);
    // Data bus time of `len` bytes, rounded up to whole bursts.
    sc_core::sc_time transfer_time(std::uint64_t len) const;
    double peak_bytes_per_second() const { return p_.data_rate_mts * 1e6 * p_.width_bytes; }
    const DdrTimingParams& params() const { return p_; }
    const DdrStats& stats() const { return stats_; }

private:
    struct Bank {
        std::int64_t row = -1;                                // open row, -1 = precharged
        sc_core::sc_time row_ready = sc_core::SC_ZERO_TIME;   // activate done: column commands may go
        sc_core::sc_time busy_until = sc_core::SC_ZERO_TIME;  // its last data beat: precharge may go
    };
    DdrTimingParams p_;
    sc_core::sc_time t_rcd_, t_rp_, t_cl_, t_cwl_, controller_, burst_time_;
    std::vector<Bank> banks_;
    sc_core::sc_time data_free_ = sc_core::SC_ZERO_TIME;
    DdrStats stats_;
};

}  // namespace orbvp
