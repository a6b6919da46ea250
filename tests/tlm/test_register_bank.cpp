#define BOOST_TEST_MODULE test_register_bank
#include "tlm/payload.hpp"
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/register_bank.hpp"

#include <cstring>
#include <stdexcept>

using namespace orbvp;
using sc_core::sc_time;
using sc_core::SC_NS;

namespace {

// A bank with one register of each policy; the clock is 5 ns, reads cost 2 cycles, writes 3.
struct Bank {
    RegisterBank bank{"dut.regs", sc_time(5, SC_NS), 2, 3};
    Register& ctrl = bank.add("CTRL", 0x00, 0x00000001, Access::ReadWrite, 0x0000000F);
    Register& status = bank.add("STATUS", 0x04, 0xCAFE0000, Access::ReadOnly);
    Register& cmd = bank.add("CMD", 0x08, 0, Access::WriteOnly);
    Register& irq = bank.add("IRQ", 0x0C, 0, Access::Write1Clear);
    Bank() { bank.set_warn_on_error(false); }
};

struct Access32 {
    tlm::tlm_generic_payload gp;
    unsigned char buf[8] = {};
    sc_time delay = sc_core::SC_ZERO_TIME;

    tlm::tlm_response_status run(RegisterBank& b, tlm::tlm_command cmd, std::uint64_t addr, std::uint32_t value = 0,
                                 unsigned len = 4) {
        for (int i = 0; i < 4; ++i) buf[i] = static_cast<unsigned char>(value >> (8 * i));
        orbvp::prepare_payload(gp, cmd, addr, buf, len);
        b.transport(gp, delay);
        return gp.get_response_status();
    }
    std::uint32_t value() const {
        return std::uint32_t(buf[0]) | std::uint32_t(buf[1]) << 8 | std::uint32_t(buf[2]) << 16 |
               std::uint32_t(buf[3]) << 24;
    }
};

}  // namespace

BOOST_AUTO_TEST_CASE(reset_values_are_read_back) {
    Bank b;
    Access32 a;
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x00) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(a.value() == 0x00000001u);
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x04) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(a.value() == 0xCAFE0000u);
    BOOST_TEST(a.buf[3] == 0xCA);  // little-endian on the bus
}

BOOST_AUTO_TEST_CASE(write_mask_keeps_bits_outside) {
    Bank b;
    Access32 a;
    b.ctrl.set(0xA0);
    BOOST_TEST(a.run(b.bank, tlm::TLM_WRITE_COMMAND, 0x00, 0xFFFFFFF5) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(b.ctrl.get() == 0xA5u);
}

BOOST_AUTO_TEST_CASE(write_one_clears) {
    Bank b;
    Access32 a;
    b.bank.write(0x0C, 0b1011);  // the model raises three status bits
    BOOST_TEST(a.run(b.bank, tlm::TLM_WRITE_COMMAND, 0x0C, 0b0011) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(b.irq.get() == 0b1000u);
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x0C) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(a.value() == 0b1000u);
}

BOOST_AUTO_TEST_CASE(reset_restores_every_register) {
    Bank b;
    b.ctrl.set(7);
    b.status.set(1);
    b.irq.set(0xFF);
    b.bank.reset();
    BOOST_TEST(b.bank.read(0x00) == 1u);
    BOOST_TEST(b.bank.read(0x04) == 0xCAFE0000u);
    BOOST_TEST(b.bank.read(0x0C) == 0u);
}

BOOST_AUTO_TEST_CASE(callbacks_fire_with_values) {
    Bank b;
    Access32 a;
    int writes = 0;
    std::uint32_t seen_old = 0, seen_new = 0;
    b.cmd.on_write([&](std::uint32_t o, std::uint32_t n) {
        ++writes;
        seen_old = o;
        seen_new = n;
    });
    int reads = 0;
    b.status.on_read([&](std::uint32_t stored) {
        ++reads;
        return stored | 0x42;  // a live field the model computes on read
    });
    BOOST_TEST(a.run(b.bank, tlm::TLM_WRITE_COMMAND, 0x08, 0x1234) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(writes == 1);
    BOOST_TEST(seen_old == 0u);
    BOOST_TEST(seen_new == 0x1234u);
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x04) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(reads == 1);
    BOOST_TEST(a.value() == 0xCAFE0042u);
    // The model-side accessors never run callbacks.
    b.bank.write(0x08, 5);
    BOOST_TEST(b.bank.read(0x04) == 0xCAFE0000u);
    BOOST_TEST(writes == 1);
    BOOST_TEST(reads == 1);
}

BOOST_AUTO_TEST_CASE(misuse_gets_the_right_response) {
    Bank b;
    Access32 a;
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x10) == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    BOOST_TEST(a.run(b.bank, tlm::TLM_WRITE_COMMAND, 0x04, 1) == tlm::TLM_COMMAND_ERROR_RESPONSE);
    BOOST_TEST(b.status.get() == 0xCAFE0000u);  // untouched
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x08) == tlm::TLM_COMMAND_ERROR_RESPONSE);
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x02) == tlm::TLM_BURST_ERROR_RESPONSE);
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x00, 0, 2) == tlm::TLM_BURST_ERROR_RESPONSE);
    BOOST_TEST(a.run(b.bank, tlm::TLM_READ_COMMAND, 0x00, 0, 8) == tlm::TLM_BURST_ERROR_RESPONSE);
    unsigned char be[4] = {0xFF, 0xFF, 0xFF, 0xFF};
    a.gp.set_byte_enable_ptr(be);
    a.gp.set_byte_enable_length(4);
    a.gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    b.bank.transport(a.gp, a.delay);
    BOOST_TEST(a.gp.get_response_status() == tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    BOOST_TEST(b.bank.error_count() == 7u);
    BOOST_TEST(b.bank.last_error().find("byte enables") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(error_message_names_bank_register_and_offset) {
    Bank b;
    Access32 a;
    a.run(b.bank, tlm::TLM_WRITE_COMMAND, 0x04, 1);
    BOOST_TEST(b.bank.last_error() ==
               "register bank 'dut.regs': write to read-only register STATUS (write at offset 0x4, length 4)");
}

BOOST_AUTO_TEST_CASE(latency_in_cycles_is_added) {
    Bank b;
    Access32 a;
    a.run(b.bank, tlm::TLM_READ_COMMAND, 0x00);
    BOOST_TEST(a.delay == sc_time(10, SC_NS));
    a.run(b.bank, tlm::TLM_WRITE_COMMAND, 0x00, 1);
    BOOST_TEST(a.delay == sc_time(25, SC_NS));
    b.bank.set_latency(0, 4);
    a.run(b.bank, tlm::TLM_WRITE_COMMAND, 0x00, 1);
    BOOST_TEST(a.delay == sc_time(45, SC_NS));
}

BOOST_AUTO_TEST_CASE(declaration_errors_throw) {
    Bank b;
    BOOST_CHECK_THROW(b.bank.add("X", 0x02, 0), std::invalid_argument);
    BOOST_CHECK_THROW(b.bank.add("X", 0x04, 0), std::invalid_argument);
    BOOST_CHECK_THROW(b.bank.add("CTRL", 0x40, 0), std::invalid_argument);
    BOOST_CHECK_THROW(b.bank.read(0x40), std::out_of_range);
    BOOST_CHECK_THROW(b.bank.write(0x40, 0), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(find_listing_and_map) {
    Bank b;
    b.bank.add("LATE", 0x20, 0x7).describe("declared last, listed by offset");
    b.bank.add("EARLY", 0x10, 0);
    BOOST_TEST(b.bank.find("IRQ") == &b.irq);
    BOOST_TEST(b.bank.find("NOPE") == nullptr);
    const auto regs = b.bank.registers();
    BOOST_TEST_REQUIRE(regs.size() == 6u);
    BOOST_TEST(regs[4]->name() == "EARLY");
    BOOST_TEST(regs[5]->name() == "LATE");
    const nlohmann::json j = b.bank.to_json();
    BOOST_TEST(j["bank"] == "dut.regs");
    BOOST_TEST(j["registers"][3]["access"] == "W1C");
    BOOST_TEST(j["registers"][5]["reset"] == "0x7");
    BOOST_TEST(j["registers"][5]["description"] == "declared last, listed by offset");
}

BOOST_AUTO_TEST_CASE(debug_access_bypasses_policy_and_callbacks) {
    Bank b;
    int reads = 0;
    b.cmd.on_read([&](std::uint32_t v) {
        ++reads;
        return v;
    });
    b.cmd.set(0x55);
    tlm::tlm_generic_payload gp;
    unsigned char buf[4] = {};
    gp.set_command(tlm::TLM_READ_COMMAND);
    gp.set_address(0x08);
    gp.set_data_ptr(buf);
    gp.set_data_length(4);
    BOOST_TEST(b.bank.transport_dbg(gp) == 4u);  // write-only register, but debug sees it
    BOOST_TEST(buf[0] == 0x55);
    BOOST_TEST(reads == 0);
    gp.set_address(0x30);
    BOOST_TEST(b.bank.transport_dbg(gp) == 0u);
}
