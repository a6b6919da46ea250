#define BOOST_TEST_MODULE test_ddr_memory
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/ddr_memory.hpp"

#include <tlm_utils/simple_initiator_socket.h>

#include <cstring>
#include <vector>

using namespace orbvp;
using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_PS;

namespace {

struct Initiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Initiator> socket{"socket"};
    explicit Initiator(sc_core::sc_module_name n) : sc_module(n) {}
};

// 4 KiB DDR at 200 MHz: 10 cycles fixed read latency, 6 fixed write latency, 8 bytes per beat.
struct Bench {
    DdrMemory ddr{"ddr", 4096, sc_time(5, SC_NS), 10, 6, 8};
    Initiator cpu{"cpu"};
    Bench() { cpu.socket.bind(ddr.socket); }
};
}  // namespace
ORBVP_TEST_BENCH(Bench, bench)
namespace {

struct Txn {
    tlm::tlm_generic_payload gp;
    std::vector<unsigned char> buf;
    sc_time delay = sc_core::SC_ZERO_TIME;

    tlm::tlm_response_status run(tlm::tlm_command cmd, std::uint64_t addr, unsigned len) {
        buf.resize(len);
        gp.set_command(cmd);
        gp.set_address(addr);
        gp.set_data_ptr(buf.data());
        gp.set_data_length(len);
        if (gp.get_streaming_width() == 0) gp.set_streaming_width(len);
        gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        delay = sc_core::SC_ZERO_TIME;
        bench().cpu.socket->b_transport(gp, delay);
        return gp.get_response_status();
    }
};

}  // namespace

BOOST_AUTO_TEST_CASE(latency_is_fixed_plus_beats) {
    Txn t;
    BOOST_TEST(t.run(tlm::TLM_READ_COMMAND, 0, 1) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(t.delay == sc_time(55, SC_NS));  // (10 + 1) x 5 ns
    Txn t8;
    t8.run(tlm::TLM_READ_COMMAND, 0, 8);
    BOOST_TEST(t8.delay == sc_time(55, SC_NS));
    Txn t9;
    t9.run(tlm::TLM_READ_COMMAND, 0, 9);
    BOOST_TEST(t9.delay == sc_time(60, SC_NS));  // (10 + 2) x 5 ns
    Txn w;
    BOOST_TEST(w.run(tlm::TLM_WRITE_COMMAND, 0, 64) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(w.delay == sc_time(70, SC_NS));  // (6 + 8) x 5 ns
    BOOST_TEST(bench().ddr.read_delay(640) == sc_time(450, SC_NS));
}

BOOST_AUTO_TEST_CASE(data_round_trip_and_host_pointer) {
    Txn w;
    w.buf = {1, 2, 3, 4, 5};
    w.run(tlm::TLM_WRITE_COMMAND, 100, 5);
    BOOST_TEST(bench().ddr.data()[100] == 1);
    BOOST_TEST(bench().ddr.data()[104] == 5);
    bench().ddr.data()[200] = 0x77;  // a frame loader writes through the host pointer
    Txn r;
    r.run(tlm::TLM_READ_COMMAND, 200, 1);
    BOOST_TEST(r.buf[0] == 0x77);
}

BOOST_AUTO_TEST_CASE(out_of_range_is_an_address_error) {
    Txn t;
    BOOST_TEST(t.run(tlm::TLM_READ_COMMAND, 4096, 4) == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    Txn straddle;
    BOOST_TEST(straddle.run(tlm::TLM_WRITE_COMMAND, 4094, 4) == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    Txn last;
    BOOST_TEST(last.run(tlm::TLM_WRITE_COMMAND, 4092, 4) == tlm::TLM_OK_RESPONSE);
}

BOOST_AUTO_TEST_CASE(byte_enables_are_honoured) {
    std::memset(bench().ddr.data() + 300, 0xEE, 8);
    Txn w;
    w.buf = {1, 2, 3, 4, 5, 6, 7, 8};
    unsigned char be[4] = {0xFF, 0x00, 0x00, 0xFF};  // repeats every 4 bytes
    w.gp.set_byte_enable_ptr(be);
    w.gp.set_byte_enable_length(4);
    BOOST_TEST(w.run(tlm::TLM_WRITE_COMMAND, 300, 8) == tlm::TLM_OK_RESPONSE);
    const std::uint8_t* m = bench().ddr.data() + 300;
    const std::vector<std::uint8_t> got(m, m + 8);
    const std::vector<std::uint8_t> want = {1, 0xEE, 0xEE, 4, 5, 0xEE, 0xEE, 8};
    BOOST_TEST(got == want, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(streaming_width_revisits_addresses) {
    Txn w;
    w.buf = {1, 2, 3, 4, 5, 6};
    w.gp.set_streaming_width(2);  // a FIFO-like port: 3 writes to the same 2 bytes
    w.run(tlm::TLM_WRITE_COMMAND, 400, 6);
    BOOST_TEST(bench().ddr.data()[400] == 5);
    BOOST_TEST(bench().ddr.data()[401] == 6);
    BOOST_TEST(bench().ddr.data()[402] == 0);
}

BOOST_AUTO_TEST_CASE(dmi_grants_whole_memory_with_latencies) {
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_READ_COMMAND);
    gp.set_address(1000);
    tlm::tlm_dmi dmi;
    BOOST_TEST_REQUIRE(bench().cpu.socket->get_direct_mem_ptr(gp, dmi));
    BOOST_TEST(dmi.get_dmi_ptr() == bench().ddr.data());
    BOOST_TEST(dmi.get_start_address() == 0u);
    BOOST_TEST(dmi.get_end_address() == 4095u);
    BOOST_TEST(dmi.is_read_write_allowed());
    // (10 + 64/8) x 5 ns / 64 bytes = 1406.25 ps, (6 + 8) x 5 ns / 64 = 1093.75 ps (1 ps resolution)
    BOOST_TEST(dmi.get_read_latency() == sc_time(1406, SC_PS));
    BOOST_TEST(dmi.get_write_latency() == sc_time(1094, SC_PS));

    tlm::tlm_dmi denied;
    gp.set_address(5000);
    BOOST_TEST(!bench().cpu.socket->get_direct_mem_ptr(gp, denied));
    BOOST_TEST(denied.get_start_address() == 4096u);
}

BOOST_AUTO_TEST_CASE(dmi_hint_set_by_b_transport) {
    Txn t;
    t.run(tlm::TLM_READ_COMMAND, 0, 4);
    BOOST_TEST(t.gp.is_dmi_allowed());
}

BOOST_AUTO_TEST_CASE(debug_transport_copies_without_time_or_counts) {
    const auto tx_before = bench().ddr.transactions();
    bench().ddr.data()[4090] = 9;
    tlm::tlm_generic_payload gp;
    unsigned char buf[16] = {};
    gp.set_command(tlm::TLM_READ_COMMAND);
    gp.set_address(4090);
    gp.set_data_ptr(buf);
    gp.set_data_length(16);
    BOOST_TEST(bench().cpu.socket->transport_dbg(gp) == 6u);  // clipped at the end of memory
    BOOST_TEST(buf[0] == 9);
    BOOST_TEST(bench().ddr.transactions() == tx_before);
}

BOOST_AUTO_TEST_CASE(activity_counters_track_bytes_and_transactions) {
    const ActivityCounters before = bench().ddr.activity().snapshot();
    Txn r, w, bad;
    r.run(tlm::TLM_READ_COMMAND, 0, 32);
    w.run(tlm::TLM_WRITE_COMMAND, 0, 12);
    bad.run(tlm::TLM_READ_COMMAND, 9999, 4);  // rejected: not counted
    const ActivityCounters d = bench().ddr.activity().diff(before);
    BOOST_TEST(d.get("read_bytes") == 32u);
    BOOST_TEST(d.get("write_bytes") == 12u);
    BOOST_TEST(d.get("reads") == 1u);
    BOOST_TEST(d.get("writes") == 1u);
    BOOST_TEST(d.get("transactions") == 2u);
    BOOST_TEST(d.entries().front().event == "reads");  // declaration order is stable
}

BOOST_AUTO_TEST_CASE(activity_diff_rejects_counters_going_backwards) {
    ActivityCounters a;
    a.add("x", 5);
    ActivityCounters b;
    b.add("x", 2);
    BOOST_CHECK_THROW(b.diff(a), std::logic_error);
    ActivityCounters c;
    BOOST_CHECK_THROW(c.diff(a), std::logic_error);
}
