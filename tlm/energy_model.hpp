#pragma once
// Energy of a block = sum over its activity events of count x energy per event (dynamic)
// + static power x time (static), with costs from an EnergyTable. An event the table does not
// price is an error, never a silent zero: a missing cost would under-report energy.

#include "tlm/activity_counters.hpp"
#include "tlm/energy_table.hpp"

#include <systemc>

#include <string>

namespace orbvp {

struct Energy {
    double dynamic_pj = 0.0;
    double static_pj = 0.0;
    double total_pj() const { return dynamic_pj + static_pj; }
};

class EnergyModel {
public:
    explicit EnergyModel(EnergyTable table) : table_(std::move(table)) {}

    // Throws std::out_of_range for an unknown block and std::runtime_error for an event of
    // `counters` without a cost (naming block, event and the technology file).
    Energy energy(const std::string& block, const ActivityCounters& counters, const sc_core::sc_time& time) const;

    const EnergyTable& table() const { return table_; }

private:
    EnergyTable table_;
};

}  // namespace orbvp
