#pragma once
// What the interconnect carried: counters per initiator port, the activity counters the power
// model reads, the order of AT grants and an observer told of each finished transaction.

#include "tlm/activity_counters.hpp"
#include "tlm/interconnect/axi_port_stats.hpp"
#include "tlm/interconnect/bus_beats.hpp"

#include <systemc>
#include <tlm>

#include <cstddef>
#include <functional>
#include <vector>

namespace orbvp {

class TransferLog {
public:
    // Initiator port, read, bytes, arrival at the interconnect and end of the response.
    using Observer = std::function<void(unsigned, bool, unsigned, const sc_core::sc_time&, const sc_core::sc_time&)>;

    explicit TransferLog(const BusBeats& beats);

    AxiPortStats& port(unsigned initiator);  // grows the table to hold it
    // A port that never transferred reads as zeros.
    const AxiPortStats& stats(unsigned initiator) const;
    std::size_t initiator_count() const { return stats_.size(); }
    const ActivityCounters& activity() const { return activity_; }  // "beats", "transactions"

    // A transaction the interconnect forwards: its beats and the cycles it holds the channels.
    void count(unsigned initiator, const tlm::tlm_generic_payload& gp);
    void grant(unsigned initiator) { grants_.push_back(initiator); }
    const std::vector<unsigned>& grants() const { return grants_; }

    void on_finish(Observer f) { observer_ = std::move(f); }
    void finish(unsigned initiator, bool read, unsigned len, const sc_core::sc_time& arrival,
                const sc_core::sc_time& end) const {
        if (observer_) observer_(initiator, read, len, arrival, end);
    }

private:
    const BusBeats& beats_;
    std::vector<AxiPortStats> stats_;
    ActivityCounters activity_;
    std::vector<unsigned> grants_;
    Observer observer_;
};

}  // namespace orbvp
