// DMI for targets that must still see every access. TLM-2.0's DMI hands the initiator a pointer
// and a latency, and the target then sees nothing of the accesses; but the platform's on-chip
// memories count every access (reads, writes, bytes: the energy model's input) and charge its
// cycles (latency + one per port word), and RAM1's port arbiter books each one on a port. So an
// initiator that wants DMI attaches a DmiTaps extension to its request (get_direct_mem_ptr);
// each component on the way that must see the accesses adds its tap (initiator side first),
// and the initiator calls the taps, in that order, for every access it serves through the
// pointer: the counts and the delay are those b_transport would have given. A target that
// needs a tap refuses DMI to a request without the extension.
#pragma once
#include <systemc>
#include <tlm>
#include <vector>

namespace orbvp {

class DirectAccessTap {
public:
    virtual ~DirectAccessTap() = default;
    // An access of `length` bytes served through DMI at `delay` past SystemC time: does what
    // the component's b_transport does besides moving the data, adding its time to `delay`.
    virtual void direct_access(bool write, unsigned length, sc_core::sc_time& delay) = 0;
};

struct DmiTaps : tlm::tlm_extension<DmiTaps> {
    std::vector<DirectAccessTap*> taps;

    tlm_extension_base* clone() const override { return new DmiTaps(*this); }
    void copy_from(const tlm_extension_base& other) override { taps = static_cast<const DmiTaps&>(other).taps; }
};

}  // namespace orbvp
