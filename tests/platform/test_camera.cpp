// The camera (platform/soc/frame_source): it writes frame i of 3 real TUM frames into DDR buffer
// i mod 2 at i / camera.fps, then names it in BUFFER_ADDR, counts it in SEQUENCE and raises its
// interrupt; an injected overrun writes the sensor's next image into the buffer it last handed
// out, counts it in OVERRUNS and raises nothing; it is served after the last frame too.
#define BOOST_TEST_MODULE test_camera
#include "tlm/testing/sc_test_main.hpp"

#include <cstring>
#include <tlm_utils/simple_initiator_socket.h>

#include "modules/common/image_io.hpp"
#include "platform/soc/frame_source.hpp"
#include "sw/camera_driver.hpp"
#include "tlm/ddr_memory.hpp"
#include "tlm/payload.hpp"

using namespace orbvp;
using sc_core::sc_time;
using sc_core::SC_MS;

namespace {

const std::vector<std::string> kFiles = {"scenarios/frames/tum_fr3_office/1341847980.722988.png",
                                         "scenarios/frames/tum_fr3_office/1341847981.726650.png",
                                         "scenarios/frames/tum_fr3_office/1341847982.730674.png"};
constexpr std::uint64_t kBufferBytes = 640 * 480;

std::vector<GrayImage> frames() {
    std::vector<GrayImage> v;
    for (const auto& f : kFiles) v.push_back(load_gray_image(f));
    return v;
}

struct Cpu : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Cpu> socket{"socket"};
    explicit Cpu(sc_core::sc_module_name n) : sc_module(n) {}
    std::uint32_t read(std::uint32_t offset) {
        std::uint32_t v = 0;
        tlm::tlm_generic_payload gp;
        prepare_payload(gp, tlm::TLM_READ_COMMAND, offset, &v, 4);
        sc_time d = sc_core::SC_ZERO_TIME;
        socket->b_transport(gp, d);
        BOOST_TEST_REQUIRE(gp.is_response_ok());
        return v;
    }
};

struct Bench {
    std::vector<GrayImage> images = frames();
    DdrMemory ddr{"ddr", 2 * kBufferBytes, DdrTimingParams{}};
    // 100 FPS: a frame period of 10 ms, far longer than writing a VGA frame over the bus.
    FrameSource camera{"camera", images, 100.0, 0, kBufferBytes, sc_time(5, sc_core::SC_NS)};
    Cpu cpu{"cpu"};
    Bench() {
        camera.axi.bind(ddr.socket);
        cpu.socket.bind(camera.regs);
    }
    bool buffer_holds(std::uint64_t base, const GrayImage& f) const {
        return std::memcmp(ddr.data() + base, f.row(0), kBufferBytes) == 0;
    }
};
ORBVP_TEST_BENCH(Bench, bench)

}  // namespace

BOOST_AUTO_TEST_CASE(delivers_frames_and_counts_overruns) {
    Bench& b = bench();
    testing::spawn("cpu", [&b] {
        b.camera.irq.wait_raised();  // frame 0 at t = 0
        BOOST_TEST(b.cpu.read(sw::camera_reg::SEQUENCE) == 1u);
        BOOST_TEST(b.cpu.read(sw::camera_reg::BUFFER_ADDR) == 0u);
        BOOST_TEST(b.buffer_holds(0, b.images[0]));
        BOOST_TEST(b.camera.frame_in_buffer(0) == 0);
        BOOST_TEST(b.camera.frame_in_buffer(kBufferBytes) == -1);
        // An overrun between frames: frame 1's image lands in frame 0's buffer at once.
        b.camera.inject_overrun(0);
        sc_core::wait(5, SC_MS);
        BOOST_TEST(b.cpu.read(sw::camera_reg::OVERRUNS) == 1u);
        BOOST_TEST(b.cpu.read(sw::camera_reg::SEQUENCE) == 1u);  // no frame delivered by it
        BOOST_TEST(b.buffer_holds(0, b.images[1]));
        // Frames 1 and 2 come on time into their own buffers.
        sc_core::wait(sc_time(21, SC_MS) - sc_core::sc_time_stamp());
        BOOST_TEST(b.cpu.read(sw::camera_reg::SEQUENCE) == 3u);
        BOOST_TEST(b.cpu.read(sw::camera_reg::BUFFER_ADDR) == 0u);
        BOOST_TEST(b.buffer_holds(kBufferBytes, b.images[1]));
        BOOST_TEST(b.buffer_holds(0, b.images[2]));
        BOOST_TEST(b.camera.frame_in_buffer(0) == 2);
        BOOST_TEST(b.camera.frame_in_buffer(kBufferBytes) == 1);
        // After the last frame the camera still overruns when asked (the sensor's next image
        // wraps to frame 0).
        b.camera.inject_overrun(0);
        sc_core::wait(5, SC_MS);
        BOOST_TEST(b.cpu.read(sw::camera_reg::OVERRUNS) == 2u);
        BOOST_TEST(b.buffer_holds(0, b.images[0]));
        BOOST_TEST(b.camera.overruns() == 2);
    });
    testing::run(sc_time(100, SC_MS));
    BOOST_TEST(b.camera.delivered() == 3);
}
