// An ARM core of the software task model: an SC_THREAD that runs software from sw/ and backs
// its sw::BusIo with TLM transactions from the core's initiator socket, with temporal
// decoupling (tlm_quantumkeeper): the core runs ahead of SystemC time by up to one quantum and
// syncs on register accesses, since those are where it meets the hardware. In the
// approximately-timed style it syncs before every bus transaction and speaks the base
// protocol's phases (its BusMaster). Bulk reads look the core's L2 cache up first (`l2`, the
// core's private path, not the bus): lines the accelerator wrote there through the ACP
// (output.path=l2) come at L2 speed, a miss goes over the bus to memory.
#pragma once
#include <functional>
#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "sw/hal/bus_io.hpp"
#include "tlm/bus_master.hpp"
#include "tlm/irq_line.hpp"

namespace orbvp {

class ArmCore : public sc_core::sc_module, public sw::BusIo {
public:
    BusMaster master;
    tlm_utils::simple_initiator_socket<BusMaster>& bus;  // master's socket: binds to the interconnect
    tlm_utils::simple_initiator_socket<ArmCore> l2;      // binds to the L2 cache's core port

    // use_dmi: bulk reads from memory take a direct pointer (DMI) instead of transactions.
    ArmCore(sc_core::sc_module_name name, IrqLine& orb_irq, IrqLine& camera_irq, bool use_dmi = true,
            double clock_hz = 2.26e9, TimingStyle style = TimingStyle::LooselyTimed);
    SC_HAS_PROCESS(ArmCore);

    // The software this core runs (set before simulation starts).
    void set_task(std::function<void(sw::BusIo&)> task) { task_ = std::move(task); }
    // Called with the bytes of each read through the L2's DMI pointer, which bypasses the L2's
    // socket, so the L2 can count it (its accesses and energy).
    void on_l2_dmi_read(std::function<void(std::uint64_t)> f) { l2_dmi_read_ = std::move(f); }
    bool finished() const { return finished_; }
    std::uint64_t dmi_bytes() const { return dmi_bytes_; }  // bytes read through DMI
    std::uint64_t l2_bytes() const { return l2_bytes_; }    // bytes read from the L2
    std::uint64_t bus_errors() const { return bus_errors_; }

    std::uint32_t read32(std::uint64_t address) override;
    void write32(std::uint64_t address, std::uint32_t value) override;
    void read_block(std::uint64_t address, void* data, std::size_t length) override;
    bool wait_for_interrupt(sw::InterruptLine line, double timeout_s) override;
    double now_seconds() override;
    void compute(std::uint64_t cpu_cycles) override;

    // For an instruction-set simulator running on this core (platform/soc/iss): a DMI grant
    // for `address` (false when refused or cpu.dmi=off), the interrupt lines' levels, and a
    // sleep until one of `lines` (bits of sw::InterruptLine) is high or `timeout_s` passed.
    bool direct_memory(std::uint64_t address, tlm::tlm_dmi& dmi);
    bool irq_level(sw::InterruptLine line) const;
    void wait_for_any(std::uint32_t lines, double timeout_s);

private:
    void run();
    tlm::tlm_response_status transfer(tlm::tlm_command cmd, std::uint64_t address, void* data, unsigned length);
    bool dmi_read(std::uint64_t address, void* data, std::size_t length);
    bool l2_read(std::uint64_t address, void* data, std::size_t length);  // false on a miss

    IrqLine& orb_irq_;
    IrqLine& camera_irq_;
    std::function<void(sw::BusIo&)> task_;
    tlm_utils::tlm_quantumkeeper qk_;
    bool use_dmi_;
    sc_core::sc_time cpu_period_;
    tlm::tlm_dmi dmi_;
    bool dmi_valid_ = false;
    std::uint64_t dmi_bytes_ = 0, l2_bytes_ = 0;
    tlm::tlm_dmi l2_dmi_;
    std::function<void(std::uint64_t)> l2_dmi_read_;
    bool l2_dmi_valid_ = false;
    bool finished_ = false;
    std::uint64_t bus_errors_ = 0;
};

}  // namespace orbvp
