#include "tlm/ddr_timing.hpp"

#include <algorithm>
#include <stdexcept>

namespace orbvp {
namespace {

bool power_of_two(std::uint64_t v) { return v != 0 && (v & (v - 1)) == 0; }
sc_core::sc_time ns(double v) { return sc_core::sc_time(v, sc_core::SC_NS); }

}  // namespace

// DDR3-1600 11-11-11 (Micron MT41K256M16, speed grade -125: tCK 1.25 ns, CL = tRCD = tRP = 11 tCK
// = 13.75 ns, CWL 8 tCK = 10 ns, 8 banks, 2 KB page per x16 chip).
const ParamTable<DdrTimingParams>& DdrTimingParams::params() {
    static const auto table =
        ParamTable<DdrTimingParams>()
            .real("ddr.data_rate_mts", &DdrTimingParams::data_rate_mts, 1600, 100, 10000, "MT/s",
                  "DDR transfers per second per pin, in millions (DDR3-1600)")
            .integer("ddr.width_bytes", &DdrTimingParams::width_bytes, 4, 1, 64, "bytes",
                     "DDR data bus width: 32 bits, two x16 chips (the Zynq-7000 / Cyclone V HPS width)")
            .real("ddr.t_rcd_ns", &DdrTimingParams::t_rcd_ns, 13.75, 0, 1000, "ns",
                  "activate to read/write, tRCD (DDR3-1600 11-11-11: 11 x 1.25 ns)")
            .real("ddr.t_rp_ns", &DdrTimingParams::t_rp_ns, 13.75, 0, 1000, "ns",
                  "precharge, tRP: closing an open row before another (11 x 1.25 ns)")
            .real("ddr.t_cl_ns", &DdrTimingParams::t_cl_ns, 13.75, 0, 1000, "ns", "read CAS latency CL (11 x 1.25 ns)")
            .real("ddr.t_cwl_ns", &DdrTimingParams::t_cwl_ns, 10, 0, 1000, "ns",
                  "write CAS latency CWL (8 x 1.25 ns at DDR3-1600)")
            .integer("ddr.banks", &DdrTimingParams::banks, 8, 1, 64, "", "DDR banks, each with one open row (DDR3: 8)")
            .integer("ddr.row_bytes", &DdrTimingParams::row_bytes, 4096, 64, 1 << 20, "bytes",
                     "bytes of one row across the rank (2 KB page per x16 chip x 2 chips); a power of two")
            .real("ddr.controller_ns", &DdrTimingParams::controller_ns, 20, 0, 1000, "ns",
                  "memory controller + PHY latency added to every access (assumption: a few controller clocks)")
            .range(10, 50, "assumption: 4 to 20 clocks of a 400 MHz controller");
    return table;
}

std::string DdrTimingParams::inconsistency() const {
    if (data_rate_mts <= 0) return "the data rate must be above 0";
    if (width_bytes == 0) return "the data width must be above 0";
    if (!power_of_two(banks)) return "the bank count must be a power of two";
    if (!power_of_two(row_bytes)) return "the row size must be a power of two";
    if (row_bytes < std::uint64_t(burst_length) * width_bytes)
        return "a row (" + std::to_string(row_bytes) + " bytes) must hold at least one BL" +
               std::to_string(burst_length) + " burst (" + std::to_string(burst_length * width_bytes) + " bytes)";
    if (t_rcd_ns < 0 || t_rp_ns < 0 || t_cl_ns < 0 || t_cwl_ns < 0 || controller_ns < 0)
        return "timings must not be negative";
    return "";
}

DdrTiming::DdrTiming(const DdrTimingParams& p)
    : p_(p),
      t_rcd_(ns(p.t_rcd_ns)),
      t_rp_(ns(p.t_rp_ns)),
      t_cl_(ns(p.t_cl_ns)),
      t_cwl_(ns(p.t_cwl_ns)),
      controller_(ns(p.controller_ns)),
      burst_time_(sc_core::sc_time(p.burst_length / (p.data_rate_mts * 1e6), sc_core::SC_SEC)),
      banks_(p.banks) {
    const std::string why = p.inconsistency();
    if (!why.empty()) throw std::invalid_argument("DDR timing: " + why);
}

sc_core::sc_time DdrTiming::transfer_time(std::uint64_t len) const {
    const std::uint64_t burst_bytes = std::uint64_t(p_.burst_length) * p_.width_bytes;
    return burst_time_ * double((len + burst_bytes - 1) / burst_bytes);
}

sc_core::sc_time DdrTiming::access(std::uint64_t address, std::uint64_t len, bool write,
                                   const sc_core::sc_time& arrival) {
    const sc_core::sc_time t = arrival + controller_;
    sc_core::sc_time last = t;
    // Address map row : bank : column, so a sequential stream walks a row, then the next bank.
    for (std::uint64_t a = address, end = address + std::max<std::uint64_t>(len, 1); a < end;) {
        const std::uint64_t seg = std::min(end, (a / p_.row_bytes + 1) * p_.row_bytes) - a;
        const std::uint64_t row_index = a / p_.row_bytes;
        Bank& b = banks_[row_index % p_.banks];
        const auto row = std::int64_t(row_index / p_.banks);
        sc_core::sc_time cas;
        if (b.row == row) {
            ++stats_.row_hits;
            cas = std::max(t, b.row_ready);
        } else {
            sc_core::sc_time act = std::max(t, b.busy_until);
            if (b.row >= 0) {
                ++stats_.row_conflicts;
                act += t_rp_;
            } else {
                ++stats_.row_empty;
            }
            b.row = row;
            b.row_ready = act + t_rcd_;
            cas = b.row_ready;
        }
        const sc_core::sc_time start = std::max(cas + (write ? t_cwl_ : t_cl_), data_free_);
        const sc_core::sc_time xfer = transfer_time(seg);
        data_free_ = b.busy_until = last = start + xfer;
        stats_.data_busy += xfer;
        a += seg;
    }
    return last;
}

}  // namespace orbvp
