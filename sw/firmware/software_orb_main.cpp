// The firmware of extractor.engine=arm with cpu.model=iss: ORB in software on the core, the
// reference model's kernels (modules/*/*_kernel.cpp) compiled for the ARM, in sw/'s software
// frame task. Each stage runs over a whole level before the next (the reference model
// interleaves the moments and the orientation per feature; the bits are the same), so that
// the core port's instruction counter, read around it, measures what the stage costs: the
// sw_orb.* counts the task model declares. Each frame's counts go back with its report.
#include <cstdio>
#include <vector>

#include "modules/descriptor/descriptor_kernel.hpp"
#include "modules/descriptor/rs_brief.hpp"
#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/gaussian/gaussian_kernel.hpp"
#include "modules/resize/resize_kernel.hpp"
#include "sw/firmware/bare_metal_bus.hpp"
#include "sw/firmware/firmware_frames.hpp"
#include "sw/software_orb_task.hpp"

using namespace orbvp;

namespace {

class MeasuredOrb {
public:
    MeasuredOrb(const port::FirmwareOrbJob& job, int levels)
        : job_(job),
          levels_(levels),
          fast_(int(job.fast_threshold)),
          gaussian_(GaussianCoefficients(job.gaussian_kernel)),
          orientation_(int(job.word_length), int(job.frac_bits)),
          rotation_(RotationSense(job.rotation)),
          polarity_(BitPolarity(job.polarity)) {
        for (const auto& p : job.pattern) pattern_.push_back({p[0], p[1], p[2], p[3]});
        fixed_ = fixed_points(pattern_);
    }

    ExtractResult extract(const GrayImage& frame) {
        stages_ = {};
        ExtractResult r;
        for (int k = 0; k < levels_; ++k) {
            LevelResult l;
            if (k == 0) l.image = frame;
            else
                measure(k, port::STAGE_PYRAMID, [&] {
                    const GrayImage& prev = r.levels.back().image;
                    const BilinearResizer resizer(prev.width, prev.height, job_.level_width[k], job_.level_height[k],
                                                  ResizeRule(job_.resize_rule), job_.pyramid_scale);
                    l.image = resizer.resize(prev);
                });
            detect(k, l);
            measure(k, port::STAGE_GAUSSIAN, [&] { l.smoothed = gaussian_.smooth(l.image); });
            measure(k, port::STAGE_DESCRIPTOR, [&] {
                for (Feature& f : l.features) f.descriptor = describe_feature(l.smoothed, f);
            });
            r.levels.push_back(std::move(l));
        }
        return r;
    }
    const port::FirmwareOrbStages& stages() const { return stages_; }

private:
    template <class Stage>
    void measure(int level, port::OrbStage stage, Stage&& run) {
        const std::uint64_t before = fw::instructions_executed();
        run();
        stages_.instructions[level][stage] += fw::instructions_executed() - before;
    }

    // FAST with its suppression, the first features.max_per_level corners kept in raster order
    // (the host checks features.selection = raster), their moments and orientations.
    void detect(int k, LevelResult& l) {
        std::vector<Corner> corners;
        measure(k, port::STAGE_FAST, [&] { corners = fast_.detect(l.image, int(job_.border), &l.fast_activity); });
        l.detected = int(corners.size());
        const int kept = std::min(l.detected, int(job_.max_per_level));
        l.dropped = l.detected - kept;
        l.features.resize(std::size_t(kept));
        for (int i = 0; i < kept; ++i) {
            Feature& f = l.features[std::size_t(i)];
            f.level = k;
            f.x = corners[std::size_t(i)].x;
            f.y = corners[std::size_t(i)].y;
            f.score = corners[std::size_t(i)].score;
        }
        measure(k, port::STAGE_MOMENTS, [&] {
            for (Feature& f : l.features) {
                const Moments m = disc_moments(l.image, f.x, f.y);
                f.m10 = m.m10;
                f.m01 = m.m01;
            }
        });
        measure(k, port::STAGE_ORIENTATION, [&] {
            for (Feature& f : l.features) {
                const SinCos sc = orientation(f.m10, f.m01, orientation_);
                f.sin_q = sc.sin_q;
                f.cos_q = sc.cos_q;
            }
        });
    }

    Descriptor describe_feature(const GrayImage& smoothed, const Feature& f) {
        if (rotation_ == RotationSense::RsBrief)
            return steer_bits(describe(smoothed, f.x, f.y, fixed_, polarity_), angle_bin({f.sin_q, f.cos_q}));
        rotate_pattern(pattern_, {f.sin_q, f.cos_q}, orientation_.frac_bits, rotation_, rotated_);
        return describe(smoothed, f.x, f.y, rotated_, polarity_);
    }

    port::FirmwareOrbJob job_;
    int levels_;
    FastDetector fast_;
    GaussianFilter gaussian_;
    OrientationConfig orientation_;
    RotationSense rotation_;
    BitPolarity polarity_;
    BriefPattern pattern_;
    RotatedPattern fixed_, rotated_;
    port::FirmwareOrbStages stages_{};
};

}  // namespace

int main() {
    const port::FirmwareJob job = fw::read_job();
    std::printf("orbvp software ORB firmware: %d frames of %dx%d, %d levels\n", int(job.frames), int(job.width),
                int(job.height), int(job.levels));
    fw::run_and_exit([&] {
        fw::BareMetalBus bus;
        sw::SlamFrontend frontend = fw::frontend(job);
        static MeasuredOrb orb(fw::read_orb_job(), int(job.levels));  // static: its stage counts outlive REPORT
        return sw::run_software_extraction_task(
            bus, [&](const GrayImage& frame) { return orb.extract(frame); }, frontend, fw::task_config(job),
            [&](const sw::FrameReport& r) { fw::send_report(r, &orb.stages()); });
    });
}
