#include "modules/descriptor/descriptor_module.hpp"

#include "modules/common/corner_entry.hpp"
#include "modules/common/feature_record.hpp"
#include "modules/descriptor/descriptor_cost.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"
#include "modules/descriptor/rs_brief.hpp"
#include "modules/feature_detection/moments_kernel.hpp"

namespace orbvp {

HardwareCost DescriptorModule::cost() const { return descriptor_cost(cfg_); }

DescriptorModule::DescriptorModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg),
      lb3("lb3"),
      image_ram("image_ram"),
      patch_buffer("patch_buffer"),
      ram3("ram3"),
      ram2("ram2"),
      output_buffer("output_buffer"),
      rs_brief_(cfg.orb.descriptor_rotation == RotationSense::RsBrief) {
    if (rs_brief_) points_ = fixed_points(cfg.orb.pattern);
    ev_features_ = activity_.declare("features");
    ev_tests_ = activity_.declare("bit_tests");
    ev_rotations_ = activity_.declare("point_rotations");
    // Waits the Control Unit imposes before a feature: its sin/cos, room in the Output Buffer.
    for (const char* cause : {"detection", "output_buffer"}) declare_stall(cause);
    if (cfg.descriptor.decoupled()) {
        const int side = 2 * cfg.lb3_half + 1;
        patch_.resize(std::size_t(side) * side);
        ev_patch_bytes_ = activity_.declare("patch_bytes");
    }
    if (cfg.descriptor.whole_image()) {
        const int side = 2 * cfg.lb3_half + 1;
        patch_.resize(std::size_t(side) * side);
        ev_patch_bytes_ = activity_.declare("patch_bytes");
        stall_image_ram_ = declare_stall("image_ram");
    }
    if (cfg.descriptor.rtl())
        rtl_ = std::make_unique<DescriptorRtl>(cfg.descriptor.tests_per_cycle, cfg.orb.orientation.frac_bits,
                                               cfg.lb3_half, cfg.orb.descriptor_rotation, cfg.orb.descriptor_polarity);
}

void DescriptorModule::execute(BlockCommand& c) {
    if (c.op == BlockOp::BeginLevel) {
        level_ = c.level;
        width_ = c.width;
        height_ = c.height;
        image_ram_free_ = sc_core::SC_ZERO_TIME;
    } else if (c.op == BlockOp::Describe) {
        describe_feature(c);
    } else {
        c.error = true;
    }
}

const std::uint8_t* DescriptorModule::window_at(int x, int y, int& stride, const std::uint8_t*& end,
                                                std::uint64_t& load, BlockCommand& c) {
    const int half = cfg_.lb3_half;
    load = 0;
    if (!cfg_.descriptor.whole_image()) {
        // The Control Unit holds the buffers with the feature's row at LB3's centre.
        std::uint32_t last = 0, valid = 0;
        const std::uint8_t* w = nullptr;
        if (!lb3.status(last, valid) || int(valid) != 2 * half + 1 || int(last) - half != y || !(w = lb3.window()))
            return nullptr;
        if (!cfg_.descriptor.decoupled()) {
            stride = width_;
            end = w + std::size_t(2 * half + 1) * width_;  // the window LB3's DMI grant covers
            return w + std::size_t(half) * width_ + x;
        }
        // Decoupled: the patch was captured into its queue slot as LB3 shifted (no cycles of the
        // engine's); the tests read it there.
        const int side = 2 * half + 1;
        for (int r = 0; r < side; ++r)
            std::copy_n(w + std::size_t(r) * width_ + std::size_t(x - half), side, &patch_[std::size_t(r) * side]);
        const std::uint64_t slot = std::uint64_t(c.index % cfg_.descriptor.queue_depth);
        access(patch_buffer, tlm::TLM_WRITE_COMMAND, slot * patch_.size(), patch_.data(), unsigned(patch_.size()), c);
        activity_.add(ev_patch_bytes_, patch_.size());
        stride = side;
        end = patch_.data() + patch_.size();
        return &patch_[std::size_t(half) * side + half];
    }
    // RB3 is loaded from the RAM one patch line per access on its single read port, after the
    // previous feature's load (engines share the port).
    const int side = 2 * half + 1;
    if (x < half || y < half || x + half >= width_ || y + half >= height_) return nullptr;
    const sc_core::sc_time start = std::max(command_start(), image_ram_free_);
    std::uint64_t wait = cycles_of(start - command_start());
    for (int r = 0; r < side; ++r)
        load += access(image_ram, tlm::TLM_READ_COMMAND, std::uint64_t(y - half + r) * width_ + std::uint64_t(x - half),
                       &patch_[std::size_t(r) * side], unsigned(side), c, period_ * double(wait + load));
    image_ram_free_ = start + period_ * double(load);
    load += wait;
    activity_.add(ev_patch_bytes_, std::uint64_t(side) * side);
    stalls_.add(stall_image_ram_, load);
    stride = side;
    end = patch_.data() + patch_.size();
    return &patch_[std::size_t(half) * side + half];
}

void DescriptorModule::describe_feature(BlockCommand& c) {
    std::uint8_t entry[kCornerEntryBytes];
    std::int32_t sincos[2];
    access(ram3, tlm::TLM_READ_COMMAND, std::uint64_t(c.index) * AccelConfig::kRam3EntryBytes, entry, sizeof entry, c);
    access(ram2, tlm::TLM_READ_COMMAND, std::uint64_t(c.index) * AccelConfig::kRam2EntryBytes, sincos, sizeof sincos,
           c);
    Feature f;
    f.level = level_;
    const CornerEntry corner = decode_corner(entry);
    f.x = corner.x;
    f.y = corner.y;
    f.score = corner.score;
    f.sin_q = sincos[0];
    f.cos_q = sincos[1];
    int stride = 0;
    std::uint64_t load = 0;
    const std::uint8_t* end = nullptr;
    const std::uint8_t* centre = window_at(f.x, f.y, stride, end, load, c);
    if (!centre) {
        c.error = true;
        return;
    }
    std::uint64_t compute = std::uint64_t(cfg_.descriptor.cycles_per_feature());
    if (rtl_) {  // the descriptor and its clocks are what the Verilated engine gives
        DescriptorRtlTiming timing;
        f.descriptor = rtl_->describe(centre, stride, cfg_.orb.pattern, {f.sin_q, f.cos_q}, timing);
        compute = timing.stream.total_cycles;
    } else if (rs_brief_) {  // the fixed tests, then the angle bin's bit rotation
        f.descriptor = steer_bits(describe(centre, stride, points_, cfg_.orb.descriptor_polarity, end),
                                  angle_bin({f.sin_q, f.cos_q}));
    } else {
        rotate_pattern(cfg_.orb.pattern, {f.sin_q, f.cos_q}, cfg_.orb.orientation.frac_bits,
                       cfg_.orb.descriptor_rotation, points_);
        f.descriptor = describe(centre, stride, points_, cfg_.orb.descriptor_polarity, end);
    }
    std::uint8_t record[kFeatureRecordBytes];
    encode_record(f, record);
    c.cycles = load + compute;
    c.bound_by = load > compute ? "image_ram" : "descriptor";
    access(output_buffer, tlm::TLM_WRITE_COMMAND, std::uint64_t(c.count) * kFeatureRecordBytes, record, sizeof record,
           c, period_ * double(c.cycles));
    activity_.add(ev_features_);
    activity_.add(ev_tests_, std::uint64_t(kDescriptorBits));
    if (!rs_brief_) activity_.add(ev_rotations_, 2 * std::uint64_t(kDescriptorBits));
    c.produced = 1;
}

}  // namespace orbvp
