// An initiator's DMI grant for one socket (loosely timed): asks the target once, serves later
// accesses inside the grant by memcpy through the pointer and the taps the path registered
// (dmi_taps.hpp), and forgets the grant, or a refusal, when the target invalidates it. Any
// access it does not serve (DMI refused, outside the grant, access not granted) is the
// caller's to send as a transaction, so the transaction path stays the reference.
#pragma once
#include <cstdint>
#include <systemc>
#include <tlm>

#include "tlm/dmi_taps.hpp"

namespace orbvp {

class DmiCache {
public:
    DmiCache() = default;
    DmiCache(const DmiCache&) = delete;
    DmiCache& operator=(const DmiCache&) = delete;

    // Serves the access through DMI, adding what the taps charge to `delay`; false when the
    // caller must send the transaction instead.
    bool access(tlm::tlm_fw_transport_if<>& target, tlm::tlm_command command, std::uint64_t address, void* data,
                unsigned length, sc_core::sc_time& delay);
    // The target's invalidate_direct_mem_ptr: a grant or refusal overlapping [start, end] goes.
    void invalidate(std::uint64_t start, std::uint64_t end);

private:
    bool request(tlm::tlm_fw_transport_if<>& target, tlm::tlm_command command, std::uint64_t address);

    struct Range {
        std::uint64_t start = 1, end = 0;  // empty
        bool contains(std::uint64_t a, std::uint64_t last) const { return a >= start && last <= end; }
        bool overlaps(std::uint64_t s, std::uint64_t e) const { return start <= e && s <= end; }
    };
    tlm::tlm_dmi grant_;
    Range granted_;
    Range refused_[2];  // per command (read, write): the range the target said it refuses
    DmiTaps taps_;
    tlm::tlm_generic_payload request_;
};

}  // namespace orbvp
