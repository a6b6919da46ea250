// What every block of the Feature Extractor shares: a `cmd` target socket on which the Control
// Unit sends BlockCommands, busy cycles and stall cycles by cause (what the block waited for:
// a RAM port, the bus, the descriptor's hold...), activity counters for the energy model, and
// memory access through its own initiator sockets: transactions, or loosely timed through DMI
// (debug.dmi), with the same cycles and counters.
#pragma once
#include <cstdint>
#include <functional>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "modules/accelerator/accel_config.hpp"
#include "modules/common/block_command.hpp"
#include "tlm/activity_counters.hpp"
#include "tlm/dmi_socket.hpp"
#include "tlm/hw_cost.hpp"
#include "tlm/payload.hpp"

namespace orbvp {

class AcceleratorBlock : public sc_core::sc_module {
public:
    using MemorySocket = DmiInitiatorSocket<>;
    // A memory the configuration may leave out (e.g. the whole-image RAM of descriptor.buffering).
    using OptionalMemorySocket = DmiInitiatorSocket<sc_core::SC_ZERO_OR_MORE_BOUND>;

    tlm_utils::simple_target_socket<AcceleratorBlock> cmd;

    AcceleratorBlock(sc_core::sc_module_name name, const AccelConfig& cfg);

    std::uint64_t busy_cycles() const { return busy_cycles_; }
    std::uint64_t stall_cycles() const;
    // Stall cycles by cause; every cause the block can have is declared at construction.
    const ActivityCounters& stalls() const { return stalls_; }
    const ActivityCounters& activity() const { return activity_; }
    // Block RAM the block itself holds (line buffers), in bytes; register banks are registers.
    virtual std::uint64_t storage_bytes() const { return 0; }
    // What the block is made of and what each of its activity events switches (its
    // modules/<block>/<block>_cost.*), for the resource and energy models.
    virtual HardwareCost cost() const = 0;
    // Called after every command the block finished with its absolute start and end (a trace
    // recorder); unset, a command costs one test.
    using CommandObserver = std::function<void(const BlockCommand&, const sc_core::sc_time&, const sc_core::sc_time&)>;
    void on_command_done(CommandObserver f) { observer_ = std::move(f); }

protected:
    // Does the command; sets c.cycles to the cycles the block was busy. Times inside a command
    // are offsets from its start (temporal decoupling: the start may lie ahead of SystemC time).
    virtual void execute(BlockCommand& c) = 0;

    // One memory access starting `at` into the command; returns the cycles it took (from the
    // target's annotated delay, or the time an approximately-timed bus waited). A failed access
    // sets c.error.
    std::uint64_t access(MemorySocket& s, tlm::tlm_command command, std::uint64_t address, void* data, unsigned length,
                         BlockCommand& c, const sc_core::sc_time& at = sc_core::SC_ZERO_TIME) {
        return access(*s.operator->(), s.dmi(), command, address, data, length, c, at);
    }
    std::uint64_t access(OptionalMemorySocket& s, tlm::tlm_command command, std::uint64_t address, void* data,
                         unsigned length, BlockCommand& c, const sc_core::sc_time& at = sc_core::SC_ZERO_TIME) {
        return access(*s.operator->(), s.dmi(), command, address, data, length, c, at);
    }
    std::uint64_t cycles_of(const sc_core::sc_time& t) const;
    std::size_t declare_stall(const std::string& cause) { return stalls_.declare(cause); }
    // The longer of a step's own work and its memory time; memory time beyond the work is a
    // stall of `mem_cause`, and the step is then bound by it.
    std::uint64_t bounded(std::uint64_t work, std::uint64_t mem, std::size_t mem_cause);
    // The command's bound_by: `mem_name` if memory bound more of its steps than its own work.
    const char* bound_name(const char* work_name, const char* mem_name) const {
        return mem_bound_steps_ > work_bound_steps_ ? mem_name : work_name;
    }
    // The annotated delay, relative to SystemC time now, of offset `at` into the command.
    sc_core::sc_time local_from(const sc_core::sc_time& at) const;
    // Absolute time the current command began (may lie ahead of SystemC time).
    const sc_core::sc_time& command_start() const { return command_start_; }

    const AccelConfig& cfg_;
    sc_core::sc_time period_;
    ActivityCounters activity_;
    ActivityCounters stalls_;

private:
    std::uint64_t access(tlm::tlm_fw_transport_if<>& target, DmiCache& dmi, tlm::tlm_command command,
                         std::uint64_t address, void* data, unsigned length, BlockCommand& c,
                         const sc_core::sc_time& at);
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    CommandObserver observer_;
    tlm::tlm_generic_payload payload_;  // for access(): a block has one memory access in flight
    sc_core::sc_time command_start_;    // absolute time the current command began
    std::uint64_t busy_cycles_ = 0;
    int work_bound_steps_ = 0, mem_bound_steps_ = 0;  // of the current command
};

// Sends one command to a block's cmd socket from `initiator`, advancing `local` by its cycles.
// `gp` is the sender's own payload, reused for every command it sends (constructing a payload
// allocates, and a block sends thousands of commands a frame); a sender has one in flight.
template <class Socket>
BlockCommand send_command(Socket& initiator, BlockCommand c, sc_core::sc_time& local, tlm::tlm_generic_payload& gp) {
    prepare_payload(gp, tlm::TLM_IGNORE_COMMAND, 0, nullptr, 0);
    gp.set_extension(&c);
    initiator->b_transport(gp, local);
    gp.clear_extension(&c);
    if (!gp.is_response_ok()) c.error = true;
    return c;
}

}  // namespace orbvp
