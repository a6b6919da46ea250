// A background bus master: the memory traffic of everything else on the SoC that shares the
// AXI bus and the DDR with the accelerator (the ARM's other tasks, a GPU, a second camera). It
// offers `traffic.bytes_per_s` in bursts of `traffic.burst_bytes`, a `traffic.write_fraction`
// of them writes, walking a DDR region of its own with up to `traffic.outstanding` bursts in
// flight; when the bus cannot take the load it falls behind (back-pressure), as a real master
// does. It runs while `running()` says so (the ARM's task), then stops.
#pragma once
#include <functional>
#include <memory>
#include <systemc>
#include <vector>

#include "tlm/bus_master.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

struct TrafficConfig {
    double bytes_per_s;  // 0: no traffic
    unsigned burst_bytes;
    double write_fraction;
    unsigned outstanding;
    unsigned region_kb;
    std::uint64_t region_base = 0;  // placed by the SoC after the feature records

    TrafficConfig() { params().set_defaults(*this); }
    static const ParamTable<TrafficConfig>& params();
    std::uint64_t region_bytes() const { return std::uint64_t(region_kb) << 10; }
};

class TrafficGenerator : public sc_core::sc_module {
public:
    BusMaster master;
    tlm_utils::simple_initiator_socket<BusMaster>& axi;  // master's socket: binds to the interconnect

    TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& cfg, TimingStyle style,
                     std::function<bool()> running);
    SC_HAS_PROCESS(TrafficGenerator);

    std::uint64_t bursts() const { return bursts_; }
    std::uint64_t bus_errors() const { return errors_; }

private:
    void run();

    TrafficConfig cfg_;
    std::function<bool()> running_;
    std::vector<std::unique_ptr<tlm::tlm_generic_payload>> slots_;
    std::vector<std::uint8_t> data_;
    std::uint64_t bursts_ = 0, errors_ = 0;
};

}  // namespace orbvp
