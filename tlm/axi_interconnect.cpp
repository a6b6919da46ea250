#include "tlm/axi_interconnect.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "tlm/hex.hpp"

namespace orbvp {
namespace {

std::string range(const AxiRegion& r) { return "[" + hex(r.base) + ", " + hex(r.last()) + "]"; }

}  // namespace

AxiInterconnect::AxiInterconnect(sc_core::sc_module_name name, sc_core::sc_time clock_period, unsigned bus_bytes,
                                 TimingStyle style)
    : sc_module(name),
      targets_in("targets_in"),
      initiators_out("initiators_out"),
      period_(clock_period),
      bus_bytes_(bus_bytes),
      style_(style) {
    if (bus_bytes == 0) throw std::invalid_argument(std::string(this->name()) + ": bus width must be > 0 bytes");
    targets_in.register_b_transport(this, &AxiInterconnect::b_transport);
    targets_in.register_get_direct_mem_ptr(this, &AxiInterconnect::get_direct_mem_ptr);
    targets_in.register_transport_dbg(this, &AxiInterconnect::transport_dbg);
    initiators_out.register_invalidate_direct_mem_ptr(this, &AxiInterconnect::invalidate_direct_mem_ptr);
    activity_.declare("transactions");
    activity_.declare("beats");
}

void AxiInterconnect::add_region(const std::string& name, std::uint64_t base, std::uint64_t size,
                                 unsigned target_port) {
    const std::string who = std::string(this->name()) + ": region '" + name + "'";
    if (size == 0) throw std::invalid_argument(who + " has size 0");
    if (base + (size - 1) < base) throw std::invalid_argument(who + " wraps around the 64-bit address space");
    const AxiRegion r{name, base, size, target_port};
    for (const AxiRegion& o : regions_)
        if (r.base <= o.last() && o.base <= r.last())
            throw std::invalid_argument(who + " " + range(r) + " overlaps region '" + o.name + "' " + range(o));
    regions_.push_back(r);
    std::sort(regions_.begin(), regions_.end(), [](const auto& a, const auto& b) { return a.base < b.base; });
}

const AxiRegion* AxiInterconnect::decode(std::uint64_t address) const {
    for (const AxiRegion& r : regions_)
        if (address >= r.base && address <= r.last()) return &r;
    return nullptr;
}

// A burst must fall entirely inside one region: AXI bursts do not cross slaves.
const AxiRegion* AxiInterconnect::decode_range(const tlm::tlm_generic_payload& gp) const {
    const AxiRegion* r = decode(gp.get_address());
    if (r == nullptr) return nullptr;
    const unsigned len = gp.get_data_length();
    const unsigned sw = gp.get_streaming_width() ? gp.get_streaming_width() : len;
    const std::uint64_t span = std::max(1u, std::min(sw, len));
    return span - 1 <= r->last() - gp.get_address() ? r : nullptr;
}

void AxiInterconnect::end_of_elaboration() {
    for (const AxiRegion& r : regions_)
        if (r.port >= initiators_out.size())
            SC_REPORT_ERROR("orbvp/axi_interconnect",
                            (std::string(name()) + ": region '" + r.name + "' maps to target port " +
                             std::to_string(r.port) + " but only " + std::to_string(initiators_out.size()) +
                             " targets are bound")
                                .c_str());
    if (targets_in.size() > 0) port_stats(targets_in.size() - 1);
}

AxiPortStats& AxiInterconnect::port_stats(unsigned id) {
    while (stats_.size() <= id) {
        stats_.emplace_back();
        waiting_.push_back(false);
        granted_.push_back(false);
        grant_events_.push_back(std::make_unique<sc_core::sc_event>());
    }
    return stats_[id];
}

const AxiPortStats& AxiInterconnect::stats(unsigned initiator_port) const {
    static const AxiPortStats none;
    return initiator_port < stats_.size() ? stats_[initiator_port] : none;
}

void AxiInterconnect::acquire(unsigned id) {
    if (!busy_) {  // nobody holds or has been granted the bus, so nobody waits either
        busy_ = true;
        last_granted_ = id;
        grant_log_.push_back(id);
        return;
    }
    waiting_[id] = true;
    while (!granted_[id]) sc_core::wait(*grant_events_[id]);
    granted_[id] = false;
}

void AxiInterconnect::release() {
    const unsigned n = static_cast<unsigned>(waiting_.size());
    for (unsigned k = 1; k <= n; ++k) {
        const unsigned cand = (last_granted_ + k) % n;
        if (!waiting_[cand]) continue;
        waiting_[cand] = false;
        granted_[cand] = true;  // the bus stays busy: ownership passes directly
        last_granted_ = cand;
        grant_log_.push_back(cand);
        grant_events_[cand]->notify(sc_core::SC_ZERO_TIME);
        return;
    }
    busy_ = false;
}

void AxiInterconnect::b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    AxiPortStats& st = port_stats(static_cast<unsigned>(id));
    const AxiRegion* r = decode_range(gp);
    if (r == nullptr) {
        // Decode error (AXI DECERR): answered by the interconnect after one address cycle.
        ++st.decode_errors;
        delay += period_;
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    const unsigned len = gp.get_data_length();
    const unsigned nbeats = beats(len);
    const sc_core::sc_time occ = occupancy(len);
    sc_core::sc_time stall;
    if (style_ == TimingStyle::LooselyTimed) {
        const sc_core::sc_time arrival = sc_core::sc_time_stamp() + delay;
        const sc_core::sc_time start = std::max(arrival, bus_free_at_);
        stall = start - arrival;
        bus_free_at_ = start + occ;
        delay += stall + occ;
    } else {
        if (delay != sc_core::SC_ZERO_TIME) {  // catch up with the initiator's local time first
            sc_core::wait(delay);
            delay = sc_core::SC_ZERO_TIME;
        }
        const sc_core::sc_time requested = sc_core::sc_time_stamp();
        acquire(static_cast<unsigned>(id));
        stall = sc_core::sc_time_stamp() - requested;
        sc_core::wait(occ);
        release();
    }
    ++st.transactions;
    st.bytes += len;
    st.beats += nbeats;
    st.stall_time += stall;
    st.bus_time += occ;
    activity_.add(std::size_t(0));
    activity_.add(std::size_t(1), nbeats);

    const sc_dt::uint64 global = gp.get_address();
    gp.set_address(global - r->base);
    initiators_out[r->port]->b_transport(gp, delay);
    gp.set_address(global);
}

bool AxiInterconnect::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    const sc_dt::uint64 global = gp.get_address();
    const AxiRegion* r = decode(global);
    if (r == nullptr) {
        // Deny over the whole hole around the address, so the initiator does not ask again.
        sc_dt::uint64 lo = 0, hi = ~sc_dt::uint64(0);
        for (const AxiRegion& o : regions_) {
            if (o.last() < global) lo = std::max<sc_dt::uint64>(lo, o.last() + 1);
            if (o.base > global) hi = std::min<sc_dt::uint64>(hi, o.base - 1);
        }
        dmi.set_start_address(lo);
        dmi.set_end_address(hi);
        dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
        return false;
    }
    gp.set_address(global - r->base);
    const bool ok = initiators_out[r->port]->get_direct_mem_ptr(gp, dmi);
    gp.set_address(global);
    // Target-local range -> global, clipped to the region (the target may be larger than the
    // window mapped here). Only the end can exceed: local addresses start at 0.
    const sc_dt::uint64 end = std::min<sc_dt::uint64>(dmi.get_end_address(), r->size - 1);
    dmi.set_start_address(dmi.get_start_address() + r->base);
    dmi.set_end_address(end + r->base);
    if (ok) {
        // DMI bypasses the bus but the data still crosses it: add its per-byte cost.
        const sc_core::sc_time per_byte = period_ / double(bus_bytes_);
        dmi.set_read_latency(dmi.get_read_latency() + per_byte);
        dmi.set_write_latency(dmi.get_write_latency() + per_byte);
    }
    return ok;
}

unsigned AxiInterconnect::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    const sc_dt::uint64 global = gp.get_address();
    const AxiRegion* r = decode(global);
    if (r == nullptr) return 0;
    const unsigned len = gp.get_data_length();
    const unsigned clipped = static_cast<unsigned>(std::min<sc_dt::uint64>(len, r->last() - global + 1));
    gp.set_address(global - r->base);
    gp.set_data_length(clipped);  // a debugger reading across regions gets the first part
    const unsigned n = initiators_out[r->port]->transport_dbg(gp);
    gp.set_data_length(len);
    gp.set_address(global);
    return n;
}

void AxiInterconnect::invalidate_direct_mem_ptr(int port, sc_dt::uint64 start, sc_dt::uint64 end) {
    for (const AxiRegion& r : regions_) {
        if (r.port != static_cast<unsigned>(port) || start > r.size - 1) continue;
        const sc_dt::uint64 gs = r.base + start;
        const sc_dt::uint64 ge = r.base + std::min<sc_dt::uint64>(end, r.size - 1);
        for (unsigned i = 0; i < targets_in.size(); ++i) targets_in[i]->invalidate_direct_mem_ptr(gs, ge);
    }
}

}  // namespace orbvp
