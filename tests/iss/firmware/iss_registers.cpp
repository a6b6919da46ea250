// Register access from firmware: the accelerator's read-only ID and VERSION, a frame register
// written and read back, and the camera's SEQUENCE before its first frame.
#include <cstdio>

#include "modules/control_unit/register_map.hpp"
#include "sw/camera_driver.hpp"
#include "sw/firmware/bare_metal_bus.hpp"

using namespace orbvp;

int main() {
    const port::FirmwareJob job = fw::read_job();
    fw::BareMetalBus bus;
    std::printf("id %08lx version %08lx\n", static_cast<unsigned long>(bus.read32(job.orb_regs + reg::ID)),
                static_cast<unsigned long>(bus.read32(job.orb_regs + reg::VERSION)));
    bus.write32(job.orb_regs + reg::FRAME_WIDTH, 320);
    std::printf("frame_width %lu\n", static_cast<unsigned long>(bus.read32(job.orb_regs + reg::FRAME_WIDTH)));
    std::printf("camera_sequence %lu\n",
                static_cast<unsigned long>(bus.read32(job.camera_base + sw::camera_reg::SEQUENCE)));
    return 0;
}
