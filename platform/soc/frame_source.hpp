// The camera: a bus master that writes frame i of the scenario into one of two DDR frame
// buffers at time i / camera.fps (line by line, over AXI, contending with the accelerator's
// DMA), then raises its interrupt. Its registers (sw/camera_driver.hpp, camera_reg) say which
// buffer holds the newest frame. Its registers answer b_transport and the base protocol's
// phases alike. A camera overrun (inject_overrun) writes into the buffer the camera last
// handed out, which the software may still be reading; the camera counts it in OVERRUNS.
// As a stream (input.path=camera_stream) it writes no DDR: frame i starts at i / camera.fps
// (the interrupt comes at its first line, BUFFER_ADDR names a window of the `stream` port),
// and its lines come out at the sensor's line rate, camera.fps x (height + camera.vblank_lines)
// lines a second; a read of the stream window answers when the lines it covers have arrived.
// The two windows (frame i in window i % 2) play the two frame buffers' part.
#pragma once
#include <string>
#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <vector>

#include "platform/frames/frame_sequence.hpp"
#include "tlm/at_target.hpp"
#include "tlm/bus_master.hpp"
#include "tlm/irq_line.hpp"
#include "tlm/register_bank.hpp"

namespace orbvp {

struct CameraStreaming {
    bool enabled = false;
    std::uint64_t base = 0;  // bus address of window 0; window 1 follows it
    int vblank_lines = 45;   // line periods of vertical blanking per frame
};

class FrameSource : public sc_core::sc_module {
public:
    BusMaster master;
    tlm_utils::simple_initiator_socket<BusMaster>& axi;  // master's socket: binds to the interconnect
    tlm_utils::simple_target_socket<FrameSource> regs;
    tlm_utils::simple_target_socket_optional<FrameSource> stream;  // the line stream (input.path=camera_stream)
    IrqLine irq;

    FrameSource(sc_core::sc_module_name name, FrameSequence frames, double fps, std::uint64_t buffer0,
                std::uint64_t buffer_bytes, sc_core::sc_time clock_period,
                TimingStyle style = TimingStyle::LooselyTimed, CameraStreaming streaming = {});
    SC_HAS_PROCESS(FrameSource);

    int delivered() const { return delivered_; }
    double decode_seconds() const { return frames_.decode_seconds(); }            // host time decoding the frames
    double decode_wait_seconds() const { return frames_.decode_wait_seconds(); }  // of it, the simulation waited for
    std::uint64_t buffer_address(int frame) const {
        return (streaming_.enabled ? streaming_.base : buffer0_) + std::uint64_t(frame % 2) * buffer_bytes_;
    }
    sc_core::sc_time line_period() const;  // of the stream
    // The frame whose pixels are in the buffer at `address` (-1: none delivered there yet).
    int frame_in_buffer(std::uint64_t address) const;
    // Fault injection: as soon as it is between frames, the camera writes the sensor's next
    // image into the buffer at `address` (a missed buffer flip) and counts an overrun.
    void inject_overrun(std::uint64_t address);
    int overruns() const { return overruns_; }

private:
    void run();  // the SC_THREAD: deliver() under ProcessGuard
    void deliver();
    void write_frame(const GrayImage& f, std::uint64_t base);
    void wait_serving_overruns(const sc_core::sc_time& due);  // until `due`, overrunning when asked
    void overrun();
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) { bank_.transport(gp, delay); }
    tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase, sc_core::sc_time& t) {
        return regs_at_.forward(0, gp, phase, t);
    }
    void stream_b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    tlm::tlm_sync_enum stream_nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                              sc_core::sc_time& t) {
        return stream_at_.forward(0, gp, phase, t);
    }
    // A read of a stream window (offset from window 0) reaching the camera at `arrival`: the
    // data, and when the last line it covers has arrived.
    sc_core::sc_time serve_stream(tlm::tlm_generic_payload& gp, const sc_core::sc_time& arrival);

    FrameSequence frames_;
    double fps_;
    std::uint64_t buffer0_, buffer_bytes_;
    RegisterBank bank_;
    AtTarget regs_at_;
    int delivered_ = 0, overruns_ = 0;
    static constexpr std::uint64_t kNoOverrun = ~std::uint64_t(0);
    std::uint64_t overrun_address_ = kNoOverrun;
    sc_core::sc_event overrun_request_;
    CameraStreaming streaming_;
    struct Window {
        GrayImage image;
        sc_core::sc_time start;  // its first line began
        bool valid = false;
    } windows_[2];
    AtTarget stream_at_;
};

}  // namespace orbvp
