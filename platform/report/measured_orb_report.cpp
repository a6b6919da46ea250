#include "platform/report/measured_orb_report.hpp"

#include <array>

#include "sw/software_orb.hpp"

namespace orbvp {
namespace {

constexpr std::array<const char*, 6> kStageNames = {"pyramid", "fast",        "gaussian",
                                                    "moments", "orientation", "descriptor"};
constexpr std::size_t kPixelStages = 3;  // pyramid, FAST and Gaussian cost per pixel, the rest per feature

}  // namespace

nlohmann::json measured_levels_json(const sw::FrameReport& r) {
    nlohmann::json levels = nlohmann::json::array();
    for (std::size_t k = 0; k < r.measured_levels.size(); ++k) {
        const sw::MeasuredLevel& l = r.measured_levels[k];
        nlohmann::json e = {{"pixels", l.pixels},
                            {"features", k < r.result.features_per_level.size() ? r.result.features_per_level[k] : 0}};
        for (std::size_t s = 0; s < kStageNames.size(); ++s) e[kStageNames[s]] = l.instructions[s];
        levels.push_back(e);
    }
    return levels;
}

nlohmann::json measured_software_orb(const std::vector<RecordedFrame>& frames) {
    std::array<double, 6> instructions{};
    double pixels = 0, resized_pixels = 0, features = 0;
    for (const RecordedFrame& r : frames)
        for (std::size_t k = 0; k < r.measured_levels.size(); ++k) {
            const sw::MeasuredLevel& l = r.measured_levels[k];
            for (std::size_t s = 0; s < instructions.size(); ++s) instructions[s] += double(l.instructions[s]);
            pixels += double(l.pixels);
            if (k > 0) resized_pixels += double(l.pixels);
            if (k < r.result.features_per_level.size()) features += r.result.features_per_level[k];
        }
    using C = sw::SoftwareOrbCost;
    const std::array<const std::string*, 6> keys = {
        &key_of(&C::pyramid_instructions_per_pixel),       &key_of(&C::fast_instructions_per_pixel),
        &key_of(&C::gaussian_instructions_per_pixel),      &key_of(&C::moments_instructions_per_feature),
        &key_of(&C::orientation_instructions_per_feature), &key_of(&C::descriptor_instructions_per_feature)};
    nlohmann::json out = nlohmann::json::object();
    for (std::size_t s = 0; s < keys.size(); ++s) {
        const double per = s == 0 ? resized_pixels : s < kPixelStages ? pixels : features;
        out[keys[s]->substr(keys[s]->find('.') + 1)] = per > 0 ? instructions[s] / per : 0.0;
    }
    return out;
}

}  // namespace orbvp
