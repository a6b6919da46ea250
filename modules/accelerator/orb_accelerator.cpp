#include "modules/accelerator/orb_accelerator.hpp"

#include "modules/common/feature_record.hpp"
#include "modules/control_unit/command_list.hpp"
#include "modules/feature_detection/moments_kernel.hpp"

namespace orbvp {
namespace {
sc_core::sc_time period(const AccelConfig& c) { return sc_core::sc_time(1.0 / c.clock_hz, sc_core::SC_SEC); }
// Two lines ping-pong in front of RAM1, or the stream's line FIFO.
int input_buffer_lines(const AccelConfig& c) { return c.paths.ddr_stream() ? c.paths.stream_buffer_lines : 2; }
}  // namespace

OrbAccelerator::OrbAccelerator(sc_core::sc_module_name name, const AccelConfig& cfg, std::uint64_t ddr_base,
                               std::uint64_t ddr_size)
    : sc_core::sc_module(name),
      imem("imem", 4 * kInstructionMemoryWords, 4, period(cfg)),
      input_buffer("input_buffer", std::uint64_t(input_buffer_lines(cfg)) * std::uint64_t(cfg.frame_max_width),
                   std::uint64_t(cfg.ram_port_bytes), period(cfg)),
      output_buffer("output_buffer", std::uint64_t(cfg.output_buffer_records) * kFeatureRecordBytes,
                    std::uint64_t(cfg.ram_port_bytes), period(cfg)),
      ram2("ram2", std::uint64_t(cfg.orb.features_max_per_level) * AccelConfig::kRam2EntryBytes,
           unsigned(cfg.ram_port_bytes), period(cfg)),
      ram3("ram3", std::uint64_t(cfg.orb.features_max_per_level) * AccelConfig::kRam3EntryBytes,
           unsigned(cfg.ram_port_bytes), period(cfg)),
      lb1("lb1", 2 * kPatchRadius + 1, cfg.frame_max_width, period(cfg)),
      lb2("lb2", kGaussianTaps, cfg.frame_max_width, period(cfg)),
      dma("dma", cfg),
      resize("resize", cfg),
      feature_detection("feature_detection", cfg),
      orientation("orientation", cfg),
      gaussian("gaussian", cfg),
      descriptor("descriptor", cfg),
      control_unit("control_unit", cfg, irq, ddr_base, ddr_size, registered_blocks()),
      no_acp_("no_acp") {
    control_unit.on_busy_change([this](bool busy) { imem.set_write_lock(busy); });
    if (!cfg.paths.output_l2()) {
        no_acp_.register_b_transport(this, &OrbAccelerator::refuse);
        dma.acp.socket.bind(no_acp_);
    }
    imem.set_write_granule(4);  // the command list is 32-bit words
    // Control Unit -> each block's command port, and its own Instruction Memory port.
    control_unit.imem.bind(imem.ports);
    control_unit.dma.bind(dma.cmd);
    control_unit.resize.bind(resize.cmd);
    control_unit.feature_detection.bind(feature_detection.cmd);
    control_unit.gaussian.bind(gaussian.cmd);
    control_unit.descriptor.bind(descriptor.cmd);
    // Data access part.
    dma.input_buffer.bind(input_buffer.ports);
    dma.output_buffer.bind(output_buffer.ports);
    // Feature Extractor: RAM1 (or the stream's Input Buffer) feeds resize, detection and the
    // Gaussian stage; the level lines' socket of each block is named ram1 either way.
    LevelLines& levels = *(levels_ = &level_lines(cfg));
    dma.ram1.bind(levels);
    resize.ram1.bind(levels);
    feature_detection.ram1.bind(levels);
    feature_detection.ram3.bind(ram3.ports);
    feature_detection.orientation.bind(orientation.cmd);
    orientation.ram3.bind(ram3.ports);
    orientation.ram2.bind(ram2.ports);
    gaussian.ram1.bind(levels);
    // The line buffers: each filled by its block, LB2 and LB3 held by the Control Unit.
    feature_detection.lb1.socket.bind(lb1.port);
    gaussian.lb2.socket.bind(lb2.port);
    control_unit.lb2.socket.bind(lb2.port);
    if (cfg.descriptor.whole_image()) {
        image_ram = std::make_unique<OnChipRam>("image_ram", cfg.descriptor.image_ram_bytes,
                                                unsigned(cfg.ram_port_bytes), period(cfg));
        gaussian.image_ram.bind(image_ram->ports);
        descriptor.image_ram.bind(image_ram->ports);
    } else {
        if (cfg.descriptor.decoupled()) {
            const std::uint64_t side = 2 * std::uint64_t(cfg.lb3_half) + 1;
            patch_buffer =
                std::make_unique<OnChipRam>("patch_buffer", std::uint64_t(cfg.descriptor.queue_depth) * side * side,
                                            unsigned(cfg.ram_port_bytes), period(cfg));
            descriptor.patch_buffer.bind(patch_buffer->ports);
        }
        lb3 = std::make_unique<LineBufferModule>("lb3", 2 * cfg.lb3_half + 1, cfg.frame_max_width, period(cfg));
        gaussian.lb3.socket.bind(lb3->port);
        descriptor.lb3.socket.bind(lb3->port);
        control_unit.lb3.socket.bind(lb3->port);
    }
    descriptor.ram3.bind(ram3.ports);
    descriptor.ram2.bind(ram2.ports);
    descriptor.output_buffer.bind(output_buffer.ports);
    if (!cfg.orb.selection.raster()) {
        feature_selection = std::make_unique<FeatureSelectionModule>("feature_selection", cfg);
        feature_selection->ram3.bind(ram3.ports);
        feature_selection->ram2.bind(ram2.ports);
        control_unit.feature_selection.bind(feature_selection->cmd);
    }
    for (const BlockRegistration& r : registered_blocks()) {
        registered_.push_back(r.make(*this, cfg));
        control_unit.block_socket(r.opcode).bind(registered_.back()->cmd);
    }
}

OrbAccelerator::LevelLines& OrbAccelerator::level_lines(const AccelConfig& cfg) {
    if (cfg.paths.ddr_stream()) {
        stream_buffer = std::make_unique<StreamBuffer>("stream_buffer", cfg.paths.stream_buffer_lines,
                                                       unsigned(cfg.frame_max_width));
        stream_buffer->ram.bind(input_buffer.ports);
        writeback_buffer = std::make_unique<OnChipRam>(
            "writeback_buffer", std::uint64_t(cfg.paths.stream_writeback_lines) * std::uint64_t(cfg.frame_max_width),
            unsigned(cfg.ram_port_bytes), period(cfg));
        resize.writeback.bind(writeback_buffer->ports);
        dma.writeback.bind(writeback_buffer->ports);
        return stream_buffer->users;
    }
    ram1 = std::make_unique<OnChipRam>("ram1", cfg.ram1_bytes(), unsigned(cfg.ram_port_bytes), period(cfg));
    ram1_ports = std::make_unique<Ram1Ports>("ram1_ports", *ram1, cfg.ram1_ports, period(cfg));
    ram1_ports->ram.bind(ram1->ports);
    return ram1_ports->users;
}

std::vector<AcceleratorBlock*> OrbAccelerator::blocks() {
    std::vector<AcceleratorBlock*> b = {&dma, &resize, &feature_detection, &orientation, &gaussian, &descriptor};
    if (feature_selection) b.push_back(feature_selection.get());
    for (const auto& r : registered_) b.push_back(r.get());
    return b;
}

std::vector<const AcceleratorBlock*> OrbAccelerator::blocks() const {
    const auto all = const_cast<OrbAccelerator*>(this)->blocks();
    return {all.begin(), all.end()};
}

std::vector<const OnChipRam*> OrbAccelerator::memories() const {
    std::vector<const OnChipRam*> m = {&imem, &input_buffer, &output_buffer};
    if (ram1) m.push_back(ram1.get());
    m.push_back(&ram2);
    m.push_back(&ram3);
    if (writeback_buffer) m.push_back(writeback_buffer.get());
    if (image_ram) m.push_back(image_ram.get());
    if (patch_buffer) m.push_back(patch_buffer.get());
    return m;
}

std::vector<const LineBufferModule*> OrbAccelerator::line_buffers() const {
    std::vector<const LineBufferModule*> b = {&lb1, &lb2};
    if (lb3) b.push_back(lb3.get());
    return b;
}

}  // namespace orbvp
