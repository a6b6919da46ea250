#define BOOST_TEST_MODULE test_memory_system
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/bus_master.hpp"
#include "tlm/ddr_memory.hpp"
#include "tlm/interconnect/axi_interconnect.hpp"
#include "tlm/payload.hpp"

#include <memory>
#include <vector>

// The bus and the DDR together: bandwidth of a stream of bursts, outstanding transactions, and
// the two timing styles agreeing when nothing contends.
using namespace orbvp;
using sc_core::sc_time;
using sc_core::SC_NS;

namespace {

constexpr std::uint64_t kBase = 0x80000000ull, kBytes = 1u << 20;

// One master on one interconnect in front of one DDR3-1600 x32 (6.4 GB/s).
struct System {
    BusMaster master;
    AxiInterconnect bus;
    DdrMemory ddr;
    System(const char* name, TimingStyle style, sc_time bus_period, unsigned bus_bytes, unsigned max_outstanding = 8)
        : master((std::string(name) + "_m").c_str(), style),
          bus((std::string(name) + "_bus").c_str(), bus_period, bus_bytes, style, max_outstanding),
          ddr((std::string(name) + "_ddr").c_str(), kBytes, DdrTimingParams{}) {
        master.socket.bind(bus.targets_in);
        bus.initiators_out.bind(ddr.socket);
        bus.add_region("ddr", kBase, kBytes, 0);
    }
};

struct Bench {
    // 64 bytes at 400 MHz (25.6 GB/s): the DDR bounds the stream.
    System wide_lt{"wide_lt", TimingStyle::LooselyTimed, sc_time(2.5, SC_NS), 64};
    System wide_at{"wide_at", TimingStyle::ApproximatelyTimed, sc_time(2.5, SC_NS), 64};
    // 8 bytes at 200 MHz (1.6 GB/s): the bus bounds it.
    System narrow{"narrow", TimingStyle::LooselyTimed, sc_time(5, SC_NS), 8};
    // One transaction in flight per initiator.
    System single{"single", TimingStyle::ApproximatelyTimed, sc_time(2.5, SC_NS), 64, 1};
};

}  // namespace
ORBVP_TEST_BENCH(Bench, bench)
namespace {

// Reads `bursts` sequential bursts of `len` bytes with up to `outstanding` in flight; returns the
// time from the first request to the last response.
sc_time stream(BusMaster& m, unsigned bursts, unsigned len, unsigned outstanding, tlm::tlm_command cmd) {
    sc_time elapsed;
    orbvp::testing::spawn("stream", [&] {
        std::vector<std::unique_ptr<tlm::tlm_generic_payload>> gp(outstanding);
        std::vector<unsigned char> buf(std::size_t(len) * outstanding);
        for (auto& g : gp) g = std::make_unique<tlm::tlm_generic_payload>();
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_time issue = t0, last = t0;
        for (unsigned i = 0; i < bursts + outstanding; ++i) {
            tlm::tlm_generic_payload& g = *gp[i % outstanding];
            if (i >= outstanding) {  // the slot's previous burst first
                issue = std::max(issue, m.end(g));
                last = std::max(last, issue);
                BOOST_TEST(g.is_response_ok());
            }
            if (i >= bursts) continue;
            prepare_payload(g, cmd, kBase + std::uint64_t(i) * len, buf.data() + std::size_t(i % outstanding) * len,
                            len);
            m.begin(g, issue);
        }
        elapsed = last - t0;
        if (last > sc_core::sc_time_stamp()) sc_core::wait(last - sc_core::sc_time_stamp());  // an LT master syncs
    });
    orbvp::testing::run();
    return elapsed;
}

double gbytes_per_s(unsigned bytes, const sc_time& t) { return bytes / t.to_seconds() / 1e9; }

}  // namespace

BOOST_AUTO_TEST_CASE(a_stream_of_bursts_reaches_the_ddr_bandwidth) {
    const double peak = bench().wide_lt.ddr.timing().peak_bytes_per_second() / 1e9;
    BOOST_TEST(peak == 6.4, boost::test_tools::tolerance(1e-9));
    const sc_time t = stream(bench().wide_lt.master, 512, 128, 8, tlm::TLM_READ_COMMAND);  // 64 KiB
    const double bw = gbytes_per_s(512 * 128, t);
    BOOST_TEST_MESSAGE("read stream, 8 outstanding: " << bw << " GB/s of " << peak);
    BOOST_TEST(bw > 0.95 * peak);
    BOOST_TEST(bw <= peak);
    const sc_time w = stream(bench().wide_lt.master, 512, 128, 8, tlm::TLM_WRITE_COMMAND);
    BOOST_TEST(gbytes_per_s(512 * 128, w) > 0.95 * peak);
    // Sequential rows walk the banks: every activate is to a closed bank, overlapped.
    BOOST_TEST(bench().wide_lt.ddr.timing().stats().row_conflicts > 0u);  // the second pass reopens rows
}

BOOST_AUTO_TEST_CASE(a_narrow_bus_bounds_the_stream) {
    const sc_time t = stream(bench().narrow.master, 512, 128, 8, tlm::TLM_READ_COMMAND);
    const double bw = gbytes_per_s(512 * 128, t);
    BOOST_TEST(bw > 0.95 * 1.6);
    BOOST_TEST(bw <= 1.6);
}

BOOST_AUTO_TEST_CASE(one_burst_in_flight_pays_every_latency) {
    const sc_time t = stream(bench().wide_lt.master, 256, 128, 1, tlm::TLM_READ_COMMAND);
    const double bw = gbytes_per_s(256 * 128, t);
    BOOST_TEST(bw < 0.5 * 6.4);  // controller + CL + burst + bus, one after the other
}

BOOST_AUTO_TEST_CASE(approximately_timed_equals_loosely_timed_without_contention) {
    for (unsigned outstanding : {1u, 4u}) {
        const sc_time lt = stream(bench().wide_lt.master, 300, 128, outstanding, tlm::TLM_READ_COMMAND);
        const sc_time at = stream(bench().wide_at.master, 300, 128, outstanding, tlm::TLM_READ_COMMAND);
        BOOST_TEST(at.to_seconds() == lt.to_seconds(), boost::test_tools::tolerance(0.01));
    }
}

BOOST_AUTO_TEST_CASE(max_outstanding_holds_back_end_req) {
    // With one transaction allowed in flight, the second request is accepted (END_REQ) only
    // after the first one's response.
    BusMaster& m = bench().single.master;
    sc_time first_done, second_accepted;
    orbvp::testing::spawn("two", [&] {
        unsigned char a[64], b[64];
        tlm::tlm_generic_payload g1, g2;
        prepare_payload(g1, tlm::TLM_READ_COMMAND, kBase, a, 64);
        prepare_payload(g2, tlm::TLM_READ_COMMAND, kBase + 64, b, 64);
        m.begin(g1, sc_core::sc_time_stamp());
        m.begin(g2, sc_core::sc_time_stamp());
        second_accepted = sc_core::sc_time_stamp();
        first_done = m.end(g1);
        m.end(g2);
    });
    orbvp::testing::run();
    BOOST_TEST(second_accepted > first_done);
}
