// trace.vcd: the run's waveform, written from the TraceRecorder rather than by SystemC's VCD
// writer, which samples signals at SystemC time: a temporally decoupled block works ahead of
// it, so its busy flag would show at the wrong time (or not at all). Signals: each block's
// busy (its commands, back to back merged), the accelerator's BUSY (orb_busy: the Control
// Unit's commands), a bus grant per initiator (a transaction of it in flight), the line
// counters of detection and of the Gaussian stage (the line being processed), the held line
// buffers' HOLD and both interrupt lines, each in the scope of its SystemC module (soc.orb.dma's
// busy, soc.axi's grant_cpu0, soc.orb's irq). No $date section, so two equal runs give
// byte-identical files; time unit: the kernel's resolution.
//
// Written while the run goes on: each add() writes the changes before its batch's `until` to a
// temporary file beside `path` (path + ".body"), so a long run holds only the changes around
// that time. Which signals the file declares (a block's line counter, a line buffer's HOLD) is
// known at the end only, and with it their identifiers: the body names signals by identifiers
// in the order they first changed, and finish() writes the declarations and copies the body
// with each identifier replaced by the declared one.
#pragma once
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "platform/trace/trace_recorder.hpp"

namespace orbvp {

class Waveform {
public:
    Waveform(const std::string& path, const TraceRecorder& rec);
    ~Waveform();  // removes the temporary file
    Waveform(const Waveform&) = delete;
    Waveform& operator=(const Waveform&) = delete;

    void add(const TraceBatch& batch);
    // With TraceRecorder::take_all() and the run's last tick; throws std::runtime_error when a
    // file cannot be written.
    void finish(const TraceBatch& last, std::uint64_t end_tick);

private:
    struct Signal {
        std::string module, name;  // its module's SystemC name (soc.orb.dma) and its own (busy)
        int width = 1;
        bool declared = true;  // a line counter or a HOLD: once it has something to show
        int body_id = -1;      // its identifier in the body, from its first change on
        std::uint32_t value = 0;
        // A 1-bit signal high over a union of spans: the union being built (it may still grow).
        bool open = false, rose = false;
        TraceSpan span;
    };
    struct Change {  // 16 bytes
        std::uint64_t tick;
        std::uint32_t signal;  // index in signals_: the declaration order
        std::uint32_t value;
    };
    std::uint32_t add_signal(const std::string& module, const std::string& name, int width, bool declared);
    void busy(std::uint32_t s, const TraceSpan& span);
    void close(Signal& s, std::uint32_t index);
    std::uint32_t bus_signal(std::size_t p);

    std::string path_, body_path_;
    const TraceRecorder& rec_;
    std::ofstream body_;
    std::vector<Signal> signals_;
    std::uint32_t orb_irq_, camera_irq_, orb_busy_;
    std::vector<std::uint32_t> block_busy_, block_line_, lb_hold_, bus_grant_;
    std::size_t orb_edges_ = 0, camera_edges_ = 0, commands_ = 0;
    std::vector<TraceSpan> open_commands_;  // recorded, not yet before an `until` (they finish out of order)
    std::vector<Change> pending_;           // at or after the last `until`
    int body_ids_ = 0;
    std::uint64_t now_ = 0;
};

}  // namespace orbvp
