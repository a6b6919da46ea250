// TLM-2.0 base-protocol conformance of the platform's bus traffic: ProtocolCheckers between the
// ARM-side initiator and the interconnect, and between the accelerator's DMA and the
// interconnect, over a whole frame (register set-up, command list, frame load, record stores).
#define BOOST_TEST_MODULE test_protocol
#include "tlm/testing/sc_test_main.hpp"

#include "accel_bench.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {
ORBVP_TEST_BENCH(AccelBench, bench)
}

BOOST_AUTO_TEST_CASE(frame_traffic_follows_the_base_protocol) {
    bool done = false;
    testing::spawn("stim", [&] {
        AccelBench& b = bench();
        b.fresh();
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
        b.orb.irq.wait_raised();  // SIGNAL comes before END: BUSY may still be set
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        // Read the records back over the bus, as a driver would.
        std::vector<std::uint8_t> recs(std::size_t(b.rd(reg::FEATURES_TOTAL)) * kFeatureRecordBytes);
        BOOST_TEST(!recs.empty());
        BOOST_TEST(b.cpu.access(tlm::TLM_READ_COMMAND, kOutAddr, recs.data(), unsigned(recs.size())) ==
                   tlm::TLM_OK_RESPONSE);
        b.wr(reg::STATUS, reg::STATUS_DONE);
        done = true;
    });
    testing::run(sc_core::sc_time(100, sc_core::SC_MS));
    BOOST_REQUIRE(done);
    const AccelBench& b = bench();
    BOOST_TEST(b.cpu_check.checked() > 20u);
    BOOST_TEST(b.dma_check.checked() > 96u);  // at least one burst per frame line
    BOOST_TEST(b.cpu_check.violation_count() == 0u);
    BOOST_TEST(b.dma_check.violation_count() == 0u);
    for (const auto& v : b.cpu_check.violations()) BOOST_TEST_MESSAGE("cpu: " << v);
    for (const auto& v : b.dma_check.violations()) BOOST_TEST_MESSAGE("dma: " << v);
}
