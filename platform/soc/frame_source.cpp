#include "platform/soc/frame_source.hpp"

#include <algorithm>
#include <cstring>

#include "sw/camera_driver.hpp"
#include "tlm/payload.hpp"
#include "tlm/process_guard.hpp"

namespace orbvp {

FrameSource::FrameSource(sc_core::sc_module_name name, FrameSequence frames, double fps, std::uint64_t buffer0,
                         std::uint64_t buffer_bytes, sc_core::sc_time clock_period, TimingStyle style,
                         CameraStreaming streaming)
    : sc_core::sc_module(name),
      master("axi", style),
      axi(master.socket),
      regs("regs"),
      stream("stream"),
      frames_(std::move(frames)),
      fps_(fps),
      buffer0_(buffer0),
      buffer_bytes_(buffer_bytes),
      bank_("camera_regs", clock_period),
      regs_at_("regs_at", bank_.at_serve(),
               [this](int, tlm::tlm_generic_payload& gp, tlm::tlm_phase& ph, sc_core::sc_time& t) {
                   return regs->nb_transport_bw(gp, ph, t);
               }),
      streaming_(streaming),
      stream_at_(
          "stream_at",
          [this](tlm::tlm_generic_payload& gp) {
              return serve_stream(gp, sc_core::sc_time_stamp()) - sc_core::sc_time_stamp();
          },
          [this](int, tlm::tlm_generic_payload& gp, tlm::tlm_phase& ph, sc_core::sc_time& t) {
              return stream->nb_transport_bw(gp, ph, t);
          }) {
    regs.register_b_transport(this, &FrameSource::b_transport);
    stream.register_b_transport(this, &FrameSource::stream_b_transport);
    stream.register_nb_transport_fw(this, &FrameSource::stream_nb_transport_fw);
    regs.register_nb_transport_fw(this, &FrameSource::nb_transport_fw);
    bank_.add("SEQUENCE", sw::camera_reg::SEQUENCE, 0, Access::ReadOnly).describe("frames delivered");
    bank_.add("BUFFER_ADDR", sw::camera_reg::BUFFER_ADDR, 0, Access::ReadOnly).describe("newest frame's DDR address");
    bank_.add("IRQ_ACK", sw::camera_reg::IRQ_ACK, 0, Access::Write1Clear, 1)
        .describe("bit0: frame-ready interrupt, write 1 to acknowledge")
        .on_write([this](std::uint32_t, std::uint32_t v) {
            if (!(v & 1)) irq.lower();
        });
    bank_.add("OVERRUNS", sw::camera_reg::OVERRUNS, 0, Access::ReadOnly)
        .describe("frames written into the buffer last handed out (BUFFER_ADDR) while the software may read it");
    SC_THREAD(run);
    frames_.prefetch();  // frame 0 is decoded while the SoC elaborates
}

void FrameSource::run() {
    ProcessGuard::run(name(), [this] { deliver(); });
}

int FrameSource::frame_in_buffer(std::uint64_t address) const {
    for (int i = delivered_ - 1; i >= 0 && i >= delivered_ - 2; --i)
        if (buffer_address(i) == address) return i;
    return -1;
}

void FrameSource::inject_overrun(std::uint64_t address) {
    overrun_address_ = address;
    overrun_request_.notify(sc_core::SC_ZERO_TIME);
}

void FrameSource::write_frame(const GrayImage& f, std::uint64_t base) {
    sc_core::sc_time t = sc_core::sc_time_stamp();  // the camera writes one line at a time
    tlm::tlm_generic_payload gp;
    for (int y = 0; y < f.height; ++y) {
        prepare_payload(gp, tlm::TLM_WRITE_COMMAND, base + std::uint64_t(y) * f.width,
                        const_cast<unsigned char*>(f.row(y)), unsigned(f.width));
        t = master.transport(gp, t);
        if (!gp.is_response_ok()) SC_REPORT_ERROR(name(), "frame write got a bus error");
    }
    if (t > sc_core::sc_time_stamp()) sc_core::wait(t - sc_core::sc_time_stamp());
}

void FrameSource::overrun() {
    if (overrun_address_ == kNoOverrun) return;
    const std::uint64_t base = overrun_address_;
    overrun_address_ = kNoOverrun;
    ++overruns_;
    bank_.write(sw::camera_reg::OVERRUNS, std::uint32_t(overruns_));  // marked before the first line lands
    write_frame(frames_.frame(delivered_ % frames_.size()), base);    // the sensor's next image
}

void FrameSource::wait_serving_overruns(const sc_core::sc_time& due) {
    while (due > sc_core::sc_time_stamp()) {
        sc_core::wait(due - sc_core::sc_time_stamp(), overrun_request_);
        overrun();
    }
}

sc_core::sc_time FrameSource::line_period() const {
    return sc_core::sc_time(1.0 / (fps_ * double(frames_.height() + streaming_.vblank_lines)), sc_core::SC_SEC);
}

sc_core::sc_time FrameSource::serve_stream(tlm::tlm_generic_payload& gp, const sc_core::sc_time& arrival) {
    const std::uint64_t off = gp.get_address(), len = gp.get_data_length();
    const Window& w = windows_[off / buffer_bytes_ % 2];
    const std::uint64_t in = off % buffer_bytes_;
    const std::uint64_t frame_bytes = std::uint64_t(w.image.width) * std::uint64_t(w.image.height);
    if (!gp.is_read()) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);  // a sensor's output cannot be written
        return arrival;
    }
    if (!w.valid || off >= 2 * buffer_bytes_ || len == 0 || in + len > frame_bytes ||
        gp.get_byte_enable_ptr() != nullptr) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return arrival;
    }
    std::memcpy(gp.get_data_ptr(), w.image.pixels.data() + in, len);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    const std::uint64_t last_line = (in + len - 1) / std::uint64_t(w.image.width);
    const sc_core::sc_time ready = w.start + line_period() * double(last_line + 1);
    return std::max(arrival, ready);
}

void FrameSource::stream_b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    delay = serve_stream(gp, now + delay) - now;
}

void FrameSource::deliver() {
    const sc_core::sc_time frame_period(1.0 / fps_, sc_core::SC_SEC);
    for (int i = 0; i < frames_.size(); ++i) {
        wait_serving_overruns(frame_period * double(i));
        const std::uint64_t base = buffer_address(i);
        if (streaming_.enabled)  // the interrupt at the first line; the lines follow at the line rate
            windows_[i % 2] = {frames_.frame(i), sc_core::sc_time_stamp(), true};
        else write_frame(frames_.frame(i), base);  // decoded now, not held for the whole run
        ++delivered_;
        bank_.write(sw::camera_reg::SEQUENCE, std::uint32_t(delivered_));
        bank_.write(sw::camera_reg::BUFFER_ADDR, std::uint32_t(base));
        bank_.write(sw::camera_reg::IRQ_ACK, 1);
        irq.raise();
    }
    for (;;) {  // after the last frame the camera still overruns when a fault asks it to
        sc_core::wait(overrun_request_);
        overrun();
    }
}

}  // namespace orbvp
