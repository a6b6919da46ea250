// The real-chip HAL (sw::LinuxMmioBus) against the platform: one frame's driver (probe,
// command list, programming, START, interrupt, counters, records, acknowledge) runs once on the
// SoC through cpu0 and once on files mapped with mmap in place of the UIO/devmem windows, with a
// FIFO as the interrupt; both runs are recorded with sw::RecordingBusIo and must make the same
// accesses in the same order. The file run's registers start with what the platform's answered
// (the file is the chip's register file frozen at the interrupt), and its writes must land at
// the register map's offsets.
#define BOOST_TEST_MODULE test_mmio_hal
#include "tlm/testing/sc_test_main.hpp"

#include <atomic>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/mman.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include "modules/common/feature_record.hpp"
#include "modules/control_unit/command_list.hpp"
#include "modules/control_unit/register_map.hpp"
#include "modules/common/image_io.hpp"
#include "platform/run/scenario_run.hpp"
#include "platform/soc/soc.hpp"
#include "sw/hal/linux_mmio_bus.hpp"
#include "sw/hal/recording_bus_io.hpp"
#include "tests/cli/cli_support.hpp"

using namespace orbvp;
namespace fs = std::filesystem;

namespace {

ParamSet soc_params() {
    ParamSet p;
    SocConfig::declare(p);
    return p;
}

// One frame's driver on the SoC, recorded.
struct SocBench {
    ParamSet params = soc_params();
    SocConfig cfg = SocConfig::from(params);
    std::vector<GrayImage> frames{load_gray_image("scenarios/frames/tum_fr3_office/1341847980.722988.png")};
    Soc soc{"soc", cfg, frames};
    sw::OrbFrameJob job = standard_task_config(cfg, 1, frames[0].width, frames[0].height).job;
    std::vector<sw::BusAccess> accesses;
    sw::OrbFrameResult result;
    SocBench() {
        soc.cpu0.set_task([this](sw::BusIo& io) {
            job.frame_addr = sw::CameraDriver(io, SocConfig::kCameraRegsBase).next().buffer_addr;
            sw::RecordingBusIo rec(io);
            sw::OrbDriver orb(rec, SocConfig::kOrbRegsBase, SocConfig::kOrbImemBase);
            orb.probe();
            orb.load_program(job.levels);
            result = orb.process(job);
            accesses = rec.accesses();
        });
    }
};
ORBVP_TEST_BENCH(SocBench, bench)

const orbvp::test::ScratchDir& scratch() {
    static const orbvp::test::ScratchDir s("mmio_hal");
    return s;
}

std::string file_of(const std::string& name, std::size_t bytes) {
    const std::string path = scratch() / name;
    std::ofstream(path, std::ios::binary | std::ios::trunc);
    fs::resize_file(path, bytes);
    return path;
}

std::uint32_t word_at(const std::string& path, std::size_t offset) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(offset));
    std::uint32_t v = 0;
    in.read(reinterpret_cast<char*>(&v), 4);
    return v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(same_accesses_on_mapped_files_as_on_the_platform) {
    testing::run(sc_core::sc_time(1, sc_core::SC_SEC));
    SocBench& b = bench();
    BOOST_TEST_REQUIRE(b.soc.cpu0.finished());
    BOOST_TEST_REQUIRE(b.result.ok());
    BOOST_TEST_REQUIRE(b.result.features.size() > 500u);

    // The chip's windows as files: registers, Instruction Memory, the output records in DDR.
    const std::size_t out_bytes = std::size_t(b.job.out_capacity) * kFeatureRecordBytes;
    const std::string regs = file_of("regs", SocConfig::kOrbRegsSize), imem = file_of("imem", SocConfig::kOrbImemSize),
                      ddr = file_of("ddr", 4096 + out_bytes);
    {
        std::fstream r(regs, std::ios::binary | std::ios::in | std::ios::out);
        for (const auto& a : b.accesses)
            if (a.kind == sw::BusAccess::Read32) {
                const auto v = std::uint32_t(a.value);
                r.seekp(std::streamoff(a.address - SocConfig::kOrbRegsBase));
                r.write(reinterpret_cast<const char*>(&v), 4);
            }
        std::vector<std::uint8_t> records(b.result.features.size() * kFeatureRecordBytes);
        for (std::size_t i = 0; i < b.result.features.size(); ++i)
            encode_record(b.result.features[i], &records[i * kFeatureRecordBytes]);
        std::fstream d(ddr, std::ios::binary | std::ios::in | std::ios::out);
        d.seekp(4096);  // the window starts one page into the file, as /dev/mem's would
        d.write(reinterpret_cast<const char*>(records.data()), std::streamsize(records.size()));
    }
    const std::string fifo = scratch() / "irq";
    BOOST_TEST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);

    sw::LinuxMmioBus mmio({{SocConfig::kOrbRegsBase, SocConfig::kOrbRegsSize, regs, 0},
                           {SocConfig::kOrbImemBase, SocConfig::kOrbImemSize, imem, 0},
                           {b.job.out_addr, out_bytes, ddr, 4096}},
                          {{sw::IRQ_ORB, fifo, false}});
    // The "accelerator": when START appears in the register file, raise the interrupt.
    std::atomic<bool> started{false};
    std::thread chip([&] {
        const int fd = ::open(regs.c_str(), O_RDONLY);
        void* m = ::mmap(nullptr, SocConfig::kOrbRegsSize, PROT_READ, MAP_SHARED, fd, 0);
        const auto* ctrl = reinterpret_cast<volatile const std::uint32_t*>(static_cast<char*>(m) + reg::CTRL);
        while (!(*ctrl & reg::CTRL_START)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        started = true;
        const int irq = ::open(fifo.c_str(), O_WRONLY);
        const std::uint32_t count = 1;
        BOOST_TEST(::write(irq, &count, sizeof count) == ssize_t(sizeof count));
        ::close(irq);
        ::munmap(m, SocConfig::kOrbRegsSize);
        ::close(fd);
    });
    sw::RecordingBusIo rec(mmio);
    sw::OrbDriver orb(rec, SocConfig::kOrbRegsBase, SocConfig::kOrbImemBase);
    orb.probe();
    orb.load_program(b.job.levels);
    const sw::OrbFrameResult r = orb.process(b.job);
    chip.join();
    BOOST_TEST(started.load());

    // The same accesses, in the same order.
    const auto& hw = rec.accesses();
    BOOST_TEST(hw.size() == b.accesses.size());
    for (std::size_t i = 0; i < std::min(hw.size(), b.accesses.size()); ++i)
        BOOST_TEST((hw[i] == b.accesses[i]),
                   "access " << i << ": mmio " << hw[i].to_string() << ", platform " << b.accesses[i].to_string());
    BOOST_TEST(b.accesses.size() >
               20u);  // ID, 6 command words, 10 job registers, the interrupt, 8 counters, records, ack

    // The writes reached the register map's offsets of the files, the records came back whole.
    BOOST_TEST(word_at(regs, reg::FRAME_ADDR) == std::uint32_t(b.job.frame_addr));
    BOOST_TEST(word_at(regs, reg::FRAME_WIDTH) == 640u);
    BOOST_TEST(word_at(regs, reg::OUT_CAPACITY) == std::uint32_t(b.job.out_capacity));
    BOOST_TEST(word_at(regs, reg::CTRL) == (reg::CTRL_IRQ_EN | reg::CTRL_START));
    const auto program = standard_program(b.job.levels);
    for (std::size_t i = 0; i < program.size(); ++i) BOOST_TEST(word_at(imem, 4 * i) == program[i], "imem word " << i);
    BOOST_TEST(r.ok());
    BOOST_TEST(r.features_per_level == b.result.features_per_level);
    BOOST_REQUIRE(r.features.size() == b.result.features.size());
    for (std::size_t i = 0; i < r.features.size(); ++i) {
        const Feature &m = r.features[i], &p = b.result.features[i];
        if (m.x != p.x || m.y != p.y || m.level != p.level || m.descriptor != p.descriptor) {
            BOOST_ERROR("record " << i << " differs");
            break;
        }
    }
}

BOOST_AUTO_TEST_CASE(misuse_is_refused_with_the_reason) {
    const std::string regs = file_of("regs_misuse", 4096);
    sw::LinuxMmioBus mmio({{SocConfig::kOrbRegsBase, 4096, regs, 0}}, {});
    mmio.write32(SocConfig::kOrbRegsBase + 8, 7);
    BOOST_TEST(mmio.read32(SocConfig::kOrbRegsBase + 8) == 7u);
    auto message = [](auto&& f) {
        try {
            f();
        } catch (const sw::MmioError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    BOOST_TEST(message([&] { mmio.read32(SocConfig::kOrbRegsBase + 2); }).find("unaligned") != std::string::npos);
    BOOST_TEST(message([&] { mmio.write32(SocConfig::kOrbRegsBase + 4096, 0); }).find("0x40001000") !=
               std::string::npos);
    BOOST_TEST(message([&] {
                   mmio.wait_for_interrupt(sw::IRQ_ORB, sw::BusIo::kForever);
               }).find("no interrupt device") != std::string::npos);
    BOOST_TEST(message([] {
                   sw::LinuxMmioBus({{0x40000000, 4096, "/nonexistent/uio9", 0}}, {});
               }).find("/nonexistent/uio9") != std::string::npos);
    BOOST_TEST(message([] {
                   sw::LinuxMmioBus({}, {{sw::IRQ_ORB, "/nonexistent/uio9"}});
               }).find("/nonexistent/uio9") != std::string::npos);
}

// The driver's bounded wait on the real chip: UIO's blocking read under poll(2). A FIFO stands
// in for /dev/uioN: nothing written, the wait ends at its timeout; 4 bytes (an interrupt
// count) written, it returns at once.
BOOST_AUTO_TEST_CASE(interrupt_wait_times_out) {
    const std::string fifo = scratch() / "irq_timeout";
    BOOST_TEST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    sw::LinuxMmioBus mmio({}, {{sw::IRQ_ORB, fifo, false}});
    const auto t0 = std::chrono::steady_clock::now();
    BOOST_TEST(!mmio.wait_for_interrupt(sw::IRQ_ORB, 0.05));
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= 0.05);
    const int irq = ::open(fifo.c_str(), O_WRONLY);
    BOOST_TEST_REQUIRE(irq >= 0);
    const std::uint32_t count = 1;
    BOOST_TEST_REQUIRE(::write(irq, &count, sizeof count) == ssize_t(sizeof count));
    BOOST_TEST(mmio.wait_for_interrupt(sw::IRQ_ORB, 10.0));
    ::close(irq);
}
