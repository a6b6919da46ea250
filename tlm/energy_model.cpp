#include "tlm/energy_model.hpp"

#include <stdexcept>

namespace orbvp {

Energy EnergyModel::energy(const std::string& block, const ActivityCounters& counters,
                           const sc_core::sc_time& time) const {
    const BlockEnergy& be = table_.block(block);
    Energy e;
    for (const auto& entry : counters.entries()) {
        const auto it = be.event_pj.find(entry.event);
        if (it == be.event_pj.end())
            throw std::runtime_error("energy model: block '" + block + "' counts event '" + entry.event + "' (" +
                                     std::to_string(entry.count) + " times) but " + table_.source() +
                                     " gives it no energy cost (blocks." + block + ".events." + entry.event + ")");
        e.dynamic_pj += double(entry.count) * it->second;
    }
    // mW x s = mJ = 1e9 pJ
    e.static_pj = be.static_mw * time.to_seconds() * 1e9;
    return e;
}

}  // namespace orbvp
