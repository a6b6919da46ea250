#pragma once
// A bank of 32-bit registers behind one TLM target: decodes the offset, enforces each
// register's access policy and answers with the base-protocol response a real bus would see.
// The owning model forwards its socket's b_transport to transport().

#include "tlm/register.hpp"

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace orbvp {

class RegisterBank {
public:
    // Latencies are in cycles of clock_period and are added to the transaction's delay.
    RegisterBank(std::string name, sc_core::sc_time clock_period, unsigned read_latency_cycles = 1,
                 unsigned write_latency_cycles = 1);

    RegisterBank(const RegisterBank&) = delete;
    RegisterBank& operator=(const RegisterBank&) = delete;

    // Declares a register; throws std::invalid_argument on an unaligned or duplicate offset or
    // a duplicate name. The reference stays valid for the bank's lifetime.
    Register& add(const std::string& name, std::uint32_t offset, std::uint32_t reset_value,
                  Access access = Access::ReadWrite, std::uint32_t write_mask = 0xFFFFFFFFu);

    // Bus access: offset = payload address (target-local). Sets the response status.
    void transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    // transport() as an AtTarget serve function (the base protocol's phases): its latency.
    std::function<sc_core::sc_time(tlm::tlm_generic_payload&)> at_serve() {
        return [this](tlm::tlm_generic_payload& gp) {
            sc_core::sc_time d = sc_core::SC_ZERO_TIME;
            transport(gp, d);
            return d;
        };
    }
    // Debug access: no policy, no callbacks, no time; returns bytes transferred (0 or 4).
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);

    // Model side, bypassing policy and callbacks; throw std::out_of_range on a reserved offset.
    std::uint32_t read(std::uint32_t offset) const;
    void write(std::uint32_t offset, std::uint32_t value);

    void reset();                             // every register back to its reset value
    Register* find(const std::string& name);  // nullptr when absent
    const Register* find(const std::string& name) const;
    Register* at_offset(std::uint32_t offset);       // nullptr when reserved
    std::vector<const Register*> registers() const;  // sorted by offset, for register-map docs
    nlohmann::json to_json() const;                  // the register map as a table

    const std::string& name() const { return name_; }
    void set_clock_period(sc_core::sc_time period) { period_ = period; }
    void set_latency(unsigned read_cycles, unsigned write_cycles);
    // When true (default) every rejected access also raises SC_REPORT_WARNING.
    void set_warn_on_error(bool warn) { warn_ = warn; }
    const std::string& last_error() const { return last_error_; }
    std::uint64_t error_count() const { return errors_; }

private:
    void reject(tlm::tlm_generic_payload& gp, tlm::tlm_response_status status, const std::string& why);

    std::string name_;
    sc_core::sc_time period_;
    unsigned read_cycles_;
    unsigned write_cycles_;
    bool warn_ = true;
    std::string last_error_;
    std::uint64_t errors_ = 0;
    std::vector<std::unique_ptr<Register>> regs_;  // unique_ptr: stable addresses
    std::vector<Register*> by_word_;               // offset / 4 -> register (nullptr: reserved)
};

}  // namespace orbvp
