#include "modules/feature_extractor/orb_extractor.hpp"

#include <cmath>
#include <stdexcept>

#include "modules/feature_detection/feature_selection_kernel.hpp"
#include "modules/feature_detection/moments_kernel.hpp"

namespace orbvp {

int ExtractResult::total_features() const {
    int n = 0;
    for (const auto& l : levels) n += int(l.features.size());
    return n;
}

int ExtractResult::total_dropped() const {
    int n = 0;
    for (const auto& l : levels) n += l.dropped;
    return n;
}

OrbExtractor::OrbExtractor(OrbConfig cfg)
    : cfg_(std::move(cfg)),
      fast_(cfg_.fast_threshold),
      gaussian_(cfg_.gaussian_kernel),
      fixed_(fixed_points(cfg_.pattern)) {}

void check_frame_size(int width, int height, const OrbConfig& cfg) {
    auto side = [](int v) { return v >= kMinImageSide && v <= kMaxImageSide; };
    if (!side(width) || !side(height))
        throw std::invalid_argument("image is " + std::to_string(width) + "x" + std::to_string(height) +
                                    ", expected each side in [" + std::to_string(kMinImageSide) + ", " +
                                    std::to_string(kMaxImageSide) + "]");
    const auto sizes = pyramid_sizes(width, height, cfg.pyramid_levels, cfg.pyramid_scale);
    const LevelSize& last = sizes.back();
    if (last.width < 8 || last.height < 8)
        throw std::invalid_argument("pyramid.levels = " + std::to_string(cfg.pyramid_levels) + " makes level " +
                                    std::to_string(cfg.pyramid_levels - 1) + " " + std::to_string(last.width) + "x" +
                                    std::to_string(last.height) + ", expected at least 8x8");
}

std::vector<GrayImage> OrbExtractor::build_pyramid(const GrayImage& frame) const {
    const auto sizes = pyramid_sizes(frame.width, frame.height, cfg_.pyramid_levels, cfg_.pyramid_scale);
    std::vector<GrayImage> levels;
    levels.push_back(frame);
    for (int k = 1; k < cfg_.pyramid_levels; ++k) {
        const GrayImage& prev = levels.back();
        BilinearResizer r(prev.width, prev.height, sizes[k].width, sizes[k].height, cfg_.pyramid_rule,
                          cfg_.pyramid_scale);
        levels.push_back(r.resize(prev));
    }
    return levels;
}

LevelResult OrbExtractor::detect_level(int level, GrayImage image) const {
    LevelResult lr;
    lr.image = std::move(image);
    const auto corners = fast_.detect(lr.image, cfg_.features_border, &lr.fast_activity);
    lr.detected = int(corners.size());
    // RAM3 takes the first features.max_per_level corners; the selection chooses among them.
    const int stored = std::min(lr.detected, cfg_.features_max_per_level);
    std::vector<int> kept;
    if (cfg_.selection.raster()) {
        for (int i = 0; i < stored; ++i) kept.push_back(i);
    } else {
        std::vector<SelectionCandidate> candidates;
        for (int i = 0; i < stored; ++i) candidates.push_back({corners[i].x, corners[i].y, corners[i].score});
        kept = select_features(candidates, cfg_.selection, lr.image.width);
    }
    lr.dropped = lr.detected - int(kept.size());
    lr.features.reserve(kept.size());
    for (const int i : kept) {
        Feature f;
        f.level = level;
        f.x = corners[i].x;
        f.y = corners[i].y;
        f.score = corners[i].score;
        const Moments m = disc_moments(lr.image, f.x, f.y);
        f.m10 = m.m10;
        f.m01 = m.m01;
        const SinCos sc = orientation(m.m10, m.m01, cfg_.orientation);
        f.sin_q = sc.sin_q;
        f.cos_q = sc.cos_q;
        lr.features.push_back(f);
    }
    return lr;
}

Descriptor OrbExtractor::describe_feature(const GrayImage& smoothed, const Feature& f) const {
    if (cfg_.descriptor_rotation == RotationSense::RsBrief)
        return steer_bits(describe(smoothed, f.x, f.y, fixed_, cfg_.descriptor_polarity),
                          angle_bin({f.sin_q, f.cos_q}));
    thread_local RotatedPattern pts;  // reused: one allocation per thread, not per feature
    rotate_pattern(cfg_.pattern, {f.sin_q, f.cos_q}, cfg_.orientation.frac_bits, cfg_.descriptor_rotation, pts);
    return describe(smoothed, f.x, f.y, pts, cfg_.descriptor_polarity);
}

void OrbExtractor::describe_level(LevelResult& lr) const {
    lr.smoothed = gaussian_.smooth(lr.image);
    for (auto& f : lr.features) f.descriptor = describe_feature(lr.smoothed, f);
}

ExtractResult OrbExtractor::extract(const GrayImage& frame) const {
    check_frame_size(frame.width, frame.height, cfg_);
    ExtractResult r;
    auto levels = build_pyramid(frame);
    for (int k = 0; k < cfg_.pyramid_levels; ++k) {
        r.levels.push_back(detect_level(k, std::move(levels[k])));
        describe_level(r.levels.back());
    }
    return r;
}

double OrbExtractor::to_level0(int level, int v) const {
    return double(v) * double(float(std::pow(double(float(cfg_.pyramid_scale)), double(level))));
}

}  // namespace orbvp
