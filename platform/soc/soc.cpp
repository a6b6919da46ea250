#include "platform/soc/soc.hpp"

#include <cstdlib>

namespace {
// SystemC prints its banner before sc_main unless told not to. Every program built on the
// platform links this file (it makes the SoC), so each is quiet unless its user asks for the
// banner (SC_COPYRIGHT_MESSAGE=ENABLE).
const int kQuietSystemC = ::setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
}  // namespace

namespace orbvp {

Soc::Soc(sc_core::sc_module_name name, const SocConfig& c, FrameSequence frames)
    : sc_core::sc_module(name),
      cfg(c),
      bus("axi", c.bus_period(), unsigned(c.accel.bus_width_bytes), c.timing_style, unsigned(c.bus_max_outstanding)),
      ddr("ddr", c.ddr_bytes(), c.ddr),
      l2("l2", c.output_buffer(), c.l2, c.bus_period()),
      orb("orb", c.accel, c.ddr_base, c.ddr_bytes()),
      camera("camera", std::move(frames), c.camera_fps, c.frame_buffer(0), c.frame_buffer_bytes(), c.bus_period(),
             c.timing_style, {c.accel.paths.camera_stream(), SocConfig::kCameraStreamBase, c.camera_vblank_lines}),
      cpu0("cpu0", orb.irq, camera.irq, c.sw.cpu_dmi, c.sw.cpu_clock_hz, c.timing_style),
      traffic("traffic", c.traffic, c.timing_style, [this] { return !cpu0.finished(); }) {
    orb.dma.axi.set_style(c.timing_style);
    orb.dma.acp.set_style(c.timing_style);
    // camera_stream: the frame is the camera's stream window, not DDR.
    if (c.accel.paths.camera_stream())
        orb.control_unit.set_frame_window(SocConfig::kCameraStreamBase, 2 * c.frame_buffer_bytes());
    if (c.accel.paths.ddr_stream()) orb.control_unit.set_level_store(c.level_store(), c.accel.level_store_bytes());
    tlm_utils::tlm_quantumkeeper::set_global_quantum(sc_core::sc_time(c.timing_quantum_ns, sc_core::SC_NS));
    // Binding order numbers the ports (see initiator_names() and the regions below).
    link(cpu0.bus, bus.targets_in, "cpu0_to_axi");
    link(camera.axi, bus.targets_in, "camera_to_axi");
    link(orb.dma_master(), bus.targets_in, "dma_to_axi");
    link(traffic.axi, bus.targets_in, "traffic_to_axi");
    link(bus.initiators_out, orb.regs(), "axi_to_orb_regs");
    link(bus.initiators_out, orb.imem_port(), "axi_to_orb_imem");
    link(bus.initiators_out, camera.regs, "axi_to_camera_regs");
    link(bus.initiators_out, ddr.socket, "axi_to_ddr");
    link(bus.initiators_out, camera.stream, "axi_to_camera_stream");
    if (c.accel.paths.output_l2()) link(orb.acp_master(), l2.acp, "dma_to_l2");
    cpu0.l2.bind(l2.cpu);  // the core's own cache: no bus, no checker
    cpu0.on_l2_dmi_read([this](std::uint64_t bytes) { l2.dmi_read(bytes); });
    bus.add_region("orb.regs", SocConfig::kOrbRegsBase, SocConfig::kOrbRegsSize, 0);
    bus.add_region("orb.imem", SocConfig::kOrbImemBase, SocConfig::kOrbImemSize, 1);
    bus.add_region("camera.regs", SocConfig::kCameraRegsBase, SocConfig::kCameraRegsSize, 2);
    bus.add_region("ddr", c.ddr_base, c.ddr_bytes(), 3);
    if (c.accel.paths.camera_stream())
        bus.add_region("camera.stream", SocConfig::kCameraStreamBase, 2 * c.frame_buffer_bytes(), 4);
}

template <class From, class To>
void Soc::link(From& from, To& to, const std::string& name) {
    if (!cfg.debug_protocol_check) {
        from.bind(to);
        return;
    }
    checkers_.push_back(std::make_unique<ProtocolChecker>(("check_" + name).c_str(), true));
    from.bind(checkers_.back()->target_socket);
    checkers_.back()->initiator_socket.bind(to);
}

const std::vector<std::string>& Soc::initiator_names() {
    static const std::vector<std::string> names = {"cpu0", "camera", "orb.dma", "traffic"};
    return names;
}

std::uint64_t Soc::protocol_violations() const {
    std::uint64_t n = 0;
    for (const auto& c : checkers_) n += c->violation_count();
    return n;
}

std::string Soc::first_violation() const {
    for (const auto& c : checkers_)
        if (!c->violations().empty()) return c->violations().front();
    return "";
}

}  // namespace orbvp
