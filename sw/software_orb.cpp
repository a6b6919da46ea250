#include "sw/software_orb.hpp"

namespace orbvp::sw {

const ParamTable<SoftwareOrbCost>& SoftwareOrbCost::params() {
    static const auto table =
        ParamTable<SoftwareOrbCost>()
            .real("cpu.ipc", &SoftwareOrbCost::cpu_ipc, 1.0, 0.01, 16, "instructions/cycle",
                  "instructions per cycle cpu0 sustains on ORB in software (calibrated per core to Table II: "
                  "scenarios/calibration/fang2017_krait.yaml, fang2017_i5.yaml)")
            .real("sw_orb.pyramid_instructions_per_pixel", &SoftwareOrbCost::pyramid_instructions_per_pixel, 3, 0, 1e4,
                  "instructions",
                  "bilinear resize per output pixel, SIMD as OpenCV's resize: 2 taps x 2 passes of vector "
                  "multiply-adds, 8-16 pixels a vector (~3 instructions a pixel with loads, stores, packing)")
            .real("sw_orb.fast_instructions_per_pixel", &SoftwareOrbCost::fast_instructions_per_pixel, 4, 0, 1e4,
                  "instructions",
                  "FAST-9 per pixel with OpenCV's SIMD quick reject: 16 pixels a vector compare against "
                  "the 4 compass points, ~40 instructions per 16 pixels, plus the full test on the few candidates")
            .real("sw_orb.gaussian_instructions_per_pixel", &SoftwareOrbCost::gaussian_instructions_per_pixel, 4, 0,
                  1e4, "instructions",
                  "separable 7x7 Gaussian per pixel: 14 multiply-adds, 8 lanes a vector, with loads and packing")
            .real("sw_orb.moments_instructions_per_feature", &SoftwareOrbCost::moments_instructions_per_feature, 2200,
                  0, 1e7, "instructions",
                  "m10, m01 over the 749-pixel disc, as OpenCV's ICAngle: load, add, multiply-add per pixel (3 x 749, "
                  "rounded)")
            .real("sw_orb.orientation_instructions_per_feature", &SoftwareOrbCost::orientation_instructions_per_feature,
                  100, 0, 1e7, "instructions", "atan2 and sin/cos of one angle (fastAtan2 + sincos, ~100 instructions)")
            .real("sw_orb.descriptor_instructions_per_feature", &SoftwareOrbCost::descriptor_instructions_per_feature,
                  5600, 0, 1e7, "instructions",
                  "steered BRIEF: 512 pattern points rotated (~8 instructions each) and 256 "
                  "tests (load, load, compare, shift/or: ~6 each)");
    return table;
}

double SoftwareOrbCost::cycles(const ExtractResult& r) const {
    double instructions = 0;
    for (std::size_t k = 0; k < r.levels.size(); ++k) {
        const double pixels = double(r.levels[k].image.width) * r.levels[k].image.height;
        instructions += (k > 0 ? pyramid_instructions_per_pixel * pixels : 0) +
                        (fast_instructions_per_pixel + gaussian_instructions_per_pixel) * pixels;
        instructions += double(r.levels[k].features.size()) *
                        (moments_instructions_per_feature + orientation_instructions_per_feature +
                         descriptor_instructions_per_feature);
    }
    return instructions / cpu_ipc;
}

int run_software_orb_task(BusIo& io, const OrbExtractor& orb, const SoftwareOrbCost& cost, SlamFrontend& frontend,
                          const FrameTaskConfig& cfg, const std::function<void(const FrameReport&)>& on_frame) {
    const SoftwareExtraction extract = [&](const GrayImage& frame) {
        ExtractResult r = orb.extract(frame);
        io.compute(std::uint64_t(cost.cycles(r)));
        return r;
    };
    return run_software_extraction_task(io, extract, frontend, cfg, on_frame);
}

}  // namespace orbvp::sw
