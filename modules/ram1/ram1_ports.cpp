#include "modules/ram1/ram1_ports.hpp"

#include "tlm/clock.hpp"

namespace orbvp {

Ram1Ports::Ram1Ports(sc_core::sc_module_name name, const OnChipRam& ram1, int ports, sc_core::sc_time clock_period)
    : sc_core::sc_module(name),
      users("users"),
      ram("ram"),
      ram1_(ram1),
      period_(clock_period),
      busy_(std::size_t(ports > 0 ? ports : 1)) {
    users.register_b_transport(this, &Ram1Ports::b_transport);
    users.register_transport_dbg(this, &Ram1Ports::transport_dbg);
    users.register_get_direct_mem_ptr(this, &Ram1Ports::get_direct_mem_ptr);
    ram.register_invalidate_direct_mem_ptr(this, &Ram1Ports::invalidate_direct_mem_ptr);
}

void Ram1Ports::b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    arbitrate(gp.is_write(), gp.get_data_length(), delay);
    ram->b_transport(gp, delay);
}

void Ram1Ports::arbitrate(bool write, unsigned bytes, sc_core::sc_time& delay) {
    const sc_core::sc_time t = sc_core::sc_time_stamp();
    const std::uint64_t now = to_cycles(t, period_), at = to_cycles(t + delay, period_);
    const std::uint64_t length = ram1_.access_cycles(bytes, write);
    std::size_t best = 0;
    std::uint64_t start = ~std::uint64_t(0);
    for (std::size_t p = 0; p < busy_.size(); ++p) {
        // Nothing can start before now: intervals that ended are forgotten.
        busy_[p].expire(now);
        const std::uint64_t s = busy_[p].first_gap(at, length);
        if (s < start) start = s, best = p;
    }
    busy_[best].book(start, start + length);
    if (start > at) {
        ++conflicts_;
        conflict_cycles_ += start - at;
        delay += period_ * double(start - at);
    }
}

bool Ram1Ports::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    // RAM1 grants only with taps: then this arbiter's comes first, as it comes first on the way.
    if (DmiTaps* taps = gp.get_extension<DmiTaps>()) taps->taps.push_back(this);
    return ram->get_direct_mem_ptr(gp, dmi);
}

void Ram1Ports::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) {
    for (unsigned i = 0; i < users.size(); ++i) users[i]->invalidate_direct_mem_ptr(start, end);
}

unsigned Ram1Ports::transport_dbg(int, tlm::tlm_generic_payload& gp) { return ram->transport_dbg(gp); }

}  // namespace orbvp
