#define BOOST_TEST_MODULE test_bus_channels
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/interconnect/bus_beats.hpp"
#include "tlm/interconnect/bus_channels.hpp"

// The channel timing both styles share, without an interconnect around it: beats per length,
// a side serving one transaction at a time, and what counts as a stall.
using namespace orbvp;
using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_ZERO_TIME;

namespace {

const BusBeats kBus{sc_time(10, SC_NS), 4};  // 4 bytes at 100 MHz

sc_time ns(double v) { return sc_time(v, SC_NS); }

}  // namespace

BOOST_AUTO_TEST_CASE(beats_and_cycles_per_side) {
    BOOST_TEST(kBus.beats(0) == 1u);
    BOOST_TEST(kBus.beats(4) == 1u);
    BOOST_TEST(kBus.beats(5) == 2u);
    BOOST_TEST(kBus.request_cycles(true, 16) == 1u);  // a read's address
    BOOST_TEST(kBus.response_cycles(true, 16) == 4u);
    BOOST_TEST(kBus.request_cycles(false, 16) == 4u);  // a write's address and data
    BOOST_TEST(kBus.response_cycles(false, 16) == 1u);
    BOOST_TEST(kBus.cycles(3) == ns(30));
}

BOOST_AUTO_TEST_CASE(a_side_serves_one_transaction_at_a_time) {
    BusChannels ch(kBus);
    ch.reset(2);
    sc_time stall0 = SC_ZERO_TIME, stall1 = SC_ZERO_TIME;
    BOOST_TEST(ch.carry_request(0, false, 8, ns(0), SC_ZERO_TIME, stall0) == ns(20));  // 2 beats
    BOOST_TEST(ch.request_free(false) == ns(20));
    // Initiator 1, ready at 5 ns, waits for initiator 0 until 20 ns: a stall of 15 ns.
    BOOST_TEST(ch.carry_request(1, false, 4, ns(5), SC_ZERO_TIME, stall1) == ns(30));
    BOOST_TEST(stall1 == ns(15));
    BOOST_TEST(ch.last_request(false) == 1u);
    // Waiting behind itself is no stall.
    BOOST_TEST(ch.carry_request(1, false, 4, ns(25), SC_ZERO_TIME, stall1) == ns(40));
    BOOST_TEST(stall1 == ns(15));
    BOOST_TEST(stall0 == SC_ZERO_TIME);
}

BOOST_AUTO_TEST_CASE(read_and_write_channels_and_their_sides_are_independent) {
    BusChannels ch(kBus);
    ch.reset(2);
    sc_time stall = SC_ZERO_TIME;
    ch.carry_request(0, false, 16, ns(0), SC_ZERO_TIME, stall);  // write request side busy until 40 ns
    BOOST_TEST(ch.carry_request(1, true, 16, ns(10), SC_ZERO_TIME, stall) == ns(20));
    BOOST_TEST(ch.request_free(true) == ns(20));
    // The response side is its own: the read's four beats from the target's answer at 20 ns.
    BOOST_TEST(ch.carry_response(1, true, 16, ns(20), stall) == ns(60));
    BOOST_TEST(ch.last_response(true) == 1u);
    BOOST_TEST(ch.last_response(false) == 1u);  // untouched since reset
    BOOST_TEST(stall == SC_ZERO_TIME);
    // A response ready while another initiator's holds the side waits: 60 - 30 ns.
    BOOST_TEST(ch.carry_response(0, true, 4, ns(30), stall) == ns(70));
    BOOST_TEST(stall == ns(30));
}

BOOST_AUTO_TEST_CASE(a_grant_starts_no_earlier_than_asked) {
    BusChannels ch(kBus);
    ch.reset(2);
    sc_time stall = SC_ZERO_TIME;
    // Granted at 50 ns, ready since 20 ns: the arbiter's wait counts as a stall behind another.
    BOOST_TEST(ch.carry_request(0, true, 4, ns(20), ns(50), stall) == ns(60));
    BOOST_TEST(stall == ns(30));
    BOOST_TEST(ch.last_request(true) == 0u);
}

BOOST_AUTO_TEST_CASE(reset_starts_the_round_robin_at_port_0) {
    BusChannels ch(kBus);
    ch.reset(3);
    BOOST_TEST(ch.last_request(true) == 2u);
    BOOST_TEST(ch.last_response(false) == 2u);
    ch.reset(0);
    BOOST_TEST(ch.last_request(true) == 0u);
}
