#include "platform/run/uncertainty_sibling.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxSiblings = 4096;          // a crowded folder costs one stat per entry, then stops
constexpr std::size_t kMaxStudy = 1 << 22;  // uncertainty.json of a few hundred assumptions

std::string read_or_empty(const fs::path& p, std::size_t max) {
    try {
        return read_input_file(p.string(), "file", max);
    } catch (const std::exception&) {
        return "";
    }
}

}  // namespace

std::string uncertainty_sibling_note(const std::string& outdir, const std::string& scenario,
                                     const std::vector<std::string>& sets, const std::vector<std::string>& params) {
    if (!params.empty()) return "";
    std::error_code ec;
    const fs::path self = fs::weakly_canonical(outdir, ec);
    if (ec) return "";
    const std::string text = read_or_empty(scenario, kMaxStudy);
    std::set<fs::path> found;  // sorted: the same note whatever order the folder lists
    int seen = 0;
    for (fs::directory_iterator it(self.parent_path(), ec), end; !ec && it != end && seen < kMaxSiblings;
         it.increment(ec), ++seen) {
        const fs::path d = it->path();
        if (d == self || !fs::is_regular_file(d / "scenario.yaml", ec)) continue;
        try {
            const auto marker = nlohmann::json::parse(read_or_empty(d / ".orbvp-output", 1 << 16));
            if (marker.value("written_by", "") != "orbvp uncertainty") continue;
            if (read_or_empty(d / "scenario.yaml", kMaxStudy) != text) continue;
            const auto study = nlohmann::json::parse(read_or_empty(d / "uncertainty.json", kMaxStudy));
            if (study.value("sets", std::vector<std::string>{}) != sets) continue;
            if (!study.at("figures").at("latency_ms").contains("p5")) continue;
            found.insert(d);
        } catch (const std::exception&) {
            continue;  // not a study's folder, or one half-written
        }
    }
    if (found.empty()) return "";
    const fs::path d = *found.begin();
    const auto fig = nlohmann::json::parse(read_or_empty(d / "uncertainty.json", kMaxStudy)).at("figures");
    char b[256];
    std::snprintf(b, sizeof b, ", latency %.3g-%.3g ms, %.3g-%.3g mJ/frame (5-95 %%)%s",
                  fig["latency_ms"]["p5"].get<double>(), fig["latency_ms"]["p95"].get<double>(),
                  fig["energy_per_frame_mj"]["p5"].get<double>(), fig["energy_per_frame_mj"]["p95"].get<double>(),
                  found.size() > 1 ? (" and " + std::to_string(found.size() - 1) + " more").c_str() : "");
    return "; uncertainty study of this scenario in " + d.string() + b;
}

}  // namespace orbvp
