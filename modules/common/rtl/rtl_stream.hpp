// The loop every clocked adapter of a Verilated unit runs: inputs offered back to back, the unit
// clocked one period at a time, each result collected in the period its out_valid rises, and what
// the stream measured. The adapters differ only in how they drive an input and read a result.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace orbvp {

// What a stream of back-to-back inputs measured on the RTL.
struct RtlStreamTiming {
    std::uint64_t latency_cycles = 0;       // first input edge to its valid output
    std::uint64_t initiation_interval = 0;  // largest gap, in clocks, between consecutive results (0: one result)
    std::uint64_t total_cycles = 0;         // first input to last output
};

// Clocks `pins` (clock(), out_valid()) until `results` results have come out. Before each rising
// edge offer(i) drives input i (i < inputs) and returns whether the unit takes it at this edge,
// or drives the idle inputs (i == inputs, also once after the last result); read(k) collects
// result k. A unit still without its results after `max_cycles` is broken, not slow: `stalled`
// is thrown instead of a hang.
template <class Pins, class Offer, class Read>
RtlStreamTiming clock_stream(Pins& pins, std::size_t inputs, std::size_t results, std::uint64_t max_cycles,
                             const char* stalled, Offer&& offer, Read&& read) {
    RtlStreamTiming timing;
    std::uint64_t last_out = 0;
    std::size_t next = 0, out = 0;
    while (out < results) {
        const bool taken = offer(next) && next < inputs;
        pins.clock();
        ++timing.total_cycles;
        if (taken) ++next;
        if (timing.total_cycles > max_cycles) throw std::logic_error(stalled);
        if (!pins.out_valid()) continue;
        if (out == 0) timing.latency_cycles = timing.total_cycles;
        else timing.initiation_interval = std::max(timing.initiation_interval, timing.total_cycles - last_out);
        last_out = timing.total_cycles;
        read(out++);
    }
    offer(inputs);
    return timing;
}

}  // namespace orbvp
