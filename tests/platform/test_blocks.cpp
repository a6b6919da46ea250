// Each block of the Feature Extractor checked on its own output, after a frame on the whole
// accelerator (the blocks' cmd sockets are bound to the Control Unit): DMA LoadFrame (RAM1
// level 0 = the frame in DDR), resize (RAM1 level 1 = BilinearResizer, cycles), detection (RAM3 =
// FastDetector::detect + disc_moments), orientation (RAM2 = orientation()), Gaussian (LB3 =
// GaussianFilter::smooth), descriptor (records in DDR = OrbExtractor::describe_feature), and the
// DMA's StoreFeatures (records in DDR, in order).
#define BOOST_TEST_MODULE test_blocks
#include "tlm/testing/sc_test_main.hpp"

#include "accel_bench.hpp"
#include "modules/feature_detection/fast_kernel.hpp"
#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "modules/gaussian/gaussian_kernel.hpp"
#include "modules/orientation/orientation_kernel.hpp"
#include "modules/resize/resize_kernel.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {
ORBVP_TEST_BENCH(AccelBench, bench)

std::uint32_t le(const std::uint8_t* p, int bytes) {
    std::uint32_t v = 0;
    for (int b = 0; b < bytes; ++b) v |= std::uint32_t(p[b]) << (8 * b);
    return v;
}

struct Frame {
    bool ran = false;
    std::uint64_t ddr_read_before = 0, resize_busy_before = 0;
    std::vector<std::uint8_t> records;
    int total = 0;
};
Frame& frame_run() {
    static Frame f;
    if (f.ran) return f;
    f.ran = true;
    AccelBench& b = bench();
    f.ddr_read_before = b.ddr.read_bytes();
    f.resize_busy_before = b.orb.resize.busy_cycles();
    bool done = false;
    testing::spawn("stim", [&] {
        b.fresh(2);
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_REQUIRE(b.rd(reg::STATUS) == reg::STATUS_DONE);
        f.total = int(b.rd(reg::FEATURES_TOTAL));
        done = true;
    });
    testing::run(sc_core::sc_time(100, sc_core::SC_MS));
    BOOST_REQUIRE(done);
    f.records.assign(b.ddr.data() + (kOutAddr - kDdr),
                     b.ddr.data() + (kOutAddr - kDdr) + f.total * kFeatureRecordBytes);
    return f;
}

GrayImage ram1_level(AccelBench& b, int k, int w, int h) {
    GrayImage g(w, h);
    std::memcpy(g.pixels.data(), b.orb.ram1->data() + b.cfg.ram1_offset(k), g.pixels.size());
    return g;
}

std::vector<LevelSize> sizes() {
    return pyramid_sizes(bench().frame.width, bench().frame.height, 2, bench().cfg.orb.pyramid_scale);
}
}  // namespace

BOOST_AUTO_TEST_CASE(dma_load_frame) {
    Frame& f = frame_run();
    AccelBench& b = bench();
    const GrayImage l0 = ram1_level(b, 0, b.frame.width, b.frame.height);
    BOOST_TEST(l0.pixels == b.frame.pixels);
    BOOST_TEST(b.ddr.read_bytes() - f.ddr_read_before >= std::uint64_t(b.frame.width) * b.frame.height);
    BOOST_TEST(b.orb.dma.busy_cycles() > 0u);
}

BOOST_AUTO_TEST_CASE(resize_level1) {
    Frame& f = frame_run();
    AccelBench& b = bench();
    const auto sz = sizes();
    BOOST_TEST(sz[1].width == 213);
    BOOST_TEST(sz[1].height == 160);
    const BilinearResizer r(sz[0].width, sz[0].height, sz[1].width, sz[1].height, b.cfg.orb.pyramid_rule,
                            b.cfg.orb.pyramid_scale);
    const GrayImage expected = r.resize(b.frame);
    const GrayImage l1 = ram1_level(b, 1, sz[1].width, sz[1].height);
    BOOST_TEST(l1.pixels == expected.pixels);
    const std::uint64_t cycles = b.orb.resize.busy_cycles() - f.resize_busy_before;
    const std::uint64_t streaming = std::uint64_t(sz[1].height) * b.cfg.streaming_row_cycles(sz[1].width);
    BOOST_TEST(cycles > 0u);
    BOOST_TEST(cycles >= streaming);  // each line: max(streaming, RAM1 traffic)
    // RAM1 traffic: at most both source lines and the output line per output line, 8 bytes/cycle.
    const std::uint64_t mem_bound =
        std::uint64_t(sz[1].height) * ((2 * sz[0].width + sz[1].width) / b.cfg.ram_port_bytes + 8);
    BOOST_TEST(cycles <= std::max(streaming, mem_bound) + std::uint64_t(sz[1].height) * 8);
}

// RAM3 and RAM2 hold the last level extracted (level 1).
BOOST_AUTO_TEST_CASE(detection_ram3_and_orientation_ram2) {
    frame_run();
    AccelBench& b = bench();
    const auto sz = sizes();
    const GrayImage l1 = ram1_level(b, 1, sz[1].width, sz[1].height);
    const std::vector<Corner> corners = FastDetector(20).detect(l1, b.cfg.orb.features_border);
    const int n = int(b.rd(reg::FEATURES_L0 + 4));
    BOOST_REQUIRE(n > 20);
    BOOST_TEST(n == int(std::min<std::size_t>(corners.size(), std::size_t(b.cfg.orb.features_max_per_level))));
    BOOST_TEST(b.rd(reg::DROPPED_L0 + 4) == 0u);
    int bad3 = 0, bad2 = 0;
    for (int i = 0; i < n; ++i) {
        const std::uint8_t* e = b.orb.ram3.data() + std::size_t(i) * AccelConfig::kRam3EntryBytes;
        const Corner& c = corners[std::size_t(i)];
        const Moments m = disc_moments(l1, c.x, c.y);
        if (int(le(e, 2)) != c.x || int(le(e + 2, 2)) != c.y || int(le(e + 4, 2)) != c.score ||
            std::int32_t(le(e + 8, 4)) != m.m10 || std::int32_t(le(e + 12, 4)) != m.m01)
            ++bad3;
        const std::uint8_t* o = b.orb.ram2.data() + std::size_t(i) * AccelConfig::kRam2EntryBytes;
        const SinCos sc = orientation(m.m10, m.m01, b.cfg.orb.orientation);
        if (std::int32_t(le(o, 4)) != sc.sin_q || std::int32_t(le(o + 4, 4)) != sc.cos_q) ++bad2;
    }
    BOOST_TEST(bad3 == 0);
    BOOST_TEST(bad2 == 0);
}

BOOST_AUTO_TEST_CASE(detection_capacity_drops) {
    // A second frame with MAX_PER_LEVEL 2: RAM3 keeps the first 2 corners of each level in raster
    // order and counts the rest as dropped.
    AccelBench& b = bench();
    frame_run();
    const auto sz = sizes();
    const GrayImage l1 = ram1_level(b, 1, sz[1].width, sz[1].height);
    const std::vector<Corner> c0 = FastDetector(20).detect(b.frame, b.cfg.orb.features_border);
    const std::vector<Corner> c1 = FastDetector(20).detect(l1, b.cfg.orb.features_border);
    BOOST_REQUIRE(c0.size() > 2u);
    BOOST_REQUIRE(c1.size() > 2u);
    const std::size_t kept1 = std::min<std::size_t>(c1.size(), 2);
    bool done = false;
    testing::spawn("cap", [&] {
        b.fresh(2);
        b.wr(reg::MAX_PER_LEVEL, 2);
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == (reg::STATUS_DONE | reg::STATUS_OVERFLOW));
        BOOST_TEST(b.rd(reg::FEATURES_L0) == 2u);
        BOOST_TEST(b.rd(reg::FEATURES_L0 + 4) == std::uint32_t(kept1));
        BOOST_TEST(b.rd(reg::DROPPED_L0) == std::uint32_t(c0.size() - 2));
        BOOST_TEST(b.rd(reg::DROPPED_L0 + 4) == std::uint32_t(c1.size() - kept1));
        BOOST_TEST(b.rd(reg::DROPPED_TOTAL) == std::uint32_t(c0.size() - 2 + c1.size() - kept1));
        for (std::size_t i = 0; i < kept1; ++i) {
            const std::uint8_t* e = b.orb.ram3.data() + i * AccelConfig::kRam3EntryBytes;
            BOOST_TEST(int(le(e, 2)) == c1[i].x);
            BOOST_TEST(int(le(e + 2, 2)) == c1[i].y);
        }
        b.wr(reg::STATUS, 0xF);
        done = true;
    });
    testing::run(sc_core::sc_time(100, sc_core::SC_MS));
    BOOST_REQUIRE(done);
}

BOOST_AUTO_TEST_CASE(gaussian_lb3_lines) {
    frame_run();
    AccelBench& b = bench();
    // frame_run may have been followed by another frame; both end on level 1 of the same frame.
    const auto sz = sizes();
    const GrayImage l1 = ram1_level(b, 1, sz[1].width, sz[1].height);
    const GrayImage smoothed = GaussianFilter(b.cfg.orb.gaussian_kernel).smooth(l1);
    BOOST_REQUIRE(b.orb.lb3);
    const LineBuffer& lb3 = b.orb.lb3->contents();
    BOOST_REQUIRE(lb3.full());
    BOOST_REQUIRE(lb3.width() == sz[1].width);
    // LB3 ends holding the level's last 31 smoothed lines.
    int bad = 0;
    for (int i = 0; i < lb3.rows(); ++i)
        if (std::memcmp(lb3.row(i), smoothed.row(sz[1].height - lb3.rows() + i), std::size_t(sz[1].width)) != 0) ++bad;
    BOOST_TEST(bad == 0);
}

BOOST_AUTO_TEST_CASE(descriptors_and_store) {
    Frame& f = frame_run();
    AccelBench& b = bench();
    const OrbExtractor model(b.cfg.orb);
    const auto sz = sizes();
    GrayImage levels[2] = {b.frame, ram1_level(b, 1, sz[1].width, sz[1].height)};
    const GaussianFilter g(b.cfg.orb.gaussian_kernel);
    GrayImage smoothed[2] = {g.smooth(levels[0]), g.smooth(levels[1])};
    BOOST_REQUIRE(f.total > 0);
    std::vector<Feature> expected;
    for (int k = 0; k < 2; ++k)
        for (const Corner& c : FastDetector(20).detect(levels[k], b.cfg.orb.features_border)) {
            Feature e;
            e.level = k;
            e.x = c.x;
            e.y = c.y;
            e.score = c.score;
            const Moments m = disc_moments(levels[k], c.x, c.y);
            const SinCos sc = orientation(m.m10, m.m01, b.cfg.orb.orientation);
            e.m10 = m.m10;
            e.m01 = m.m01;
            e.sin_q = sc.sin_q;
            e.cos_q = sc.cos_q;
            e.descriptor = model.describe_feature(smoothed[k], e);
            expected.push_back(e);
        }
    BOOST_REQUIRE(int(expected.size()) == f.total);
    int bad = 0;
    for (int i = 0; i < f.total; ++i) {
        const Feature h = decode_record(f.records.data() + std::size_t(i) * kFeatureRecordBytes);
        const Feature& e = expected[std::size_t(i)];
        if (h.level != e.level || h.x != e.x || h.y != e.y || h.score != e.score || h.sin_q != e.sin_q ||
            h.cos_q != e.cos_q || h.descriptor != e.descriptor)
            ++bad;
    }
    BOOST_TEST(bad == 0);
    BOOST_TEST(b.orb.descriptor.busy_cycles() >= std::uint64_t(f.total) * b.cfg.descriptor.cycles_per_feature());
}
