// trace.vcd: the run's waveform, written from the TraceRecorder rather than by SystemC's VCD
// writer, which samples signals at SystemC time: a temporally decoupled block works ahead of
// it, so its busy flag would show at the wrong time (or not at all). Signals: each block's
// busy (its commands, back to back merged), the accelerator's BUSY (orb_busy: the Control
// Unit's commands), a bus grant per initiator (a transaction of it in flight), the line
// counters of detection and of the Gaussian stage (the line being processed), and both
// interrupt lines. No $date section, so
// two equal runs give byte-identical files; time unit: the kernel's resolution.
#pragma once
#include <iosfwd>

#include "platform/trace_recorder.hpp"

namespace orbvp {

// Writes the VCD text of everything `rec` recorded up to end_tick to `out`.
void waveform_vcd(std::ostream& out, const TraceRecorder& rec, std::uint64_t end_tick);

}  // namespace orbvp
