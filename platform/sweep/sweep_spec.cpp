#include "platform/sweep/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "platform/config/scenario.hpp"
#include "platform/config/yaml_file.hpp"
#include "platform/soc/soc_config.hpp"
#include "platform/sweep/spec_values.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;

const std::vector<std::string>& sweep_figures() {
    static const std::vector<std::string> f{"latency_ms",  "throughput_fps", "sustained_fps",     "energy_per_frame_mj",
                                            "avg_power_w", "aluts",          "registers",         "bram_bytes",
                                            "dsps",        "skipped_frames", "features_per_frame"};
    return f;
}

bool figure_is_maximized(const std::string& figure) {
    const std::string f = figure.substr(figure.rfind('.') + 1);  // summary.throughput_fps too
    return f == "throughput_fps" || f == "sustained_fps" || f == "features_per_frame";
}

namespace {

// A value as results.csv shows it and --set passes it: the parameter's canonical text, with
// reals as format_number writes them.
std::string shown(const ParamSet::Spec& s) {
    return s.kind == ParamSet::Kind::Real ? format_number(std::strtod(s.value.c_str(), nullptr)) : s.value;
}

}  // namespace

std::vector<std::string> SweepPoint::sets() const {
    std::vector<std::string> s = fixed;
    for (const auto& [k, v] : values) s.push_back(k + "=" + v);
    return s;
}

std::vector<std::string> SweepSpec::varied_keys() const {
    std::vector<std::string> k;
    if (find) k.push_back(find->parameter);
    for (const auto& g : grid) k.push_back(g.first);
    for (const auto& r : ranges) k.push_back(r.first);
    return k;
}

std::vector<std::string> SweepSpec::figures() const {
    std::vector<std::string> f = sweep_figures();
    auto add = [&](const std::string& name) {
        if (std::find(f.begin(), f.end(), name) == f.end()) f.push_back(name);
    };
    for (const auto& o : objectives) add(o);
    if (find)
        for (const auto& n : find->require.names()) add(n);
    return f;
}

SweepPoint SweepSpec::point(std::vector<std::pair<std::string, std::string>> values) const {
    std::vector<std::string> sets;
    for (const auto& [k, v] : fixed) sets.push_back(k + "=" + v);
    for (const auto& [k, v] : values) sets.push_back(k + "=" + v);
    Scenario sc;
    try {
        sc = load_scenario(scenario, sets, &SocConfig::declare);  // refuses bad values now, not mid-sweep
    } catch (const ParamError& e) {
        std::string named;
        for (const auto& [k, v] : values) named += (named.empty() ? "" : ", ") + k + "=" + v;
        throw ParamError(path + ": point {" + named + "}: " + e.what());
    }
    SweepPoint p;
    std::string key = "scenario=" + fs::weakly_canonical(scenario).string() + "\n" +
                      read_input_file(scenario, "scenario file", kMaxYamlBytes) + "\n";
    for (const auto& [k, v] : fixed) {
        p.fixed.push_back(k + "=" + shown(sc.params.spec(k)));
        key += p.fixed.back() + "\n";
    }
    for (auto& [k, v] : values) {
        v = shown(sc.params.spec(k));
        key += k + "=" + v + "\n";
    }
    p.values = std::move(values);
    p.hash = fnv1a(key);
    return p;
}

std::vector<SweepPoint> SweepSpec::points() const {
    // Random samples first (reproducible: mt19937_64's sequence is fixed by the standard, the
    // mapping to a range is ours), then each crossed with the grid.
    const ParamSet p = declared_parameters();
    std::mt19937_64 rng(seed);
    std::vector<std::vector<std::pair<std::string, std::string>>> draws(1);
    if (samples > 0) {
        draws.clear();
        for (int i = 0; i < samples; ++i) {
            std::vector<std::pair<std::string, std::string>> s;
            for (const auto& [k, r] : ranges) {
                const double u = double(rng() >> 11) * 0x1.0p-53;
                s.emplace_back(k, value_in_range(r.first, r.second, p.spec(k).kind == ParamSet::Kind::Int, u));
            }
            draws.push_back(std::move(s));
        }
    }
    std::vector<SweepPoint> out;
    std::vector<std::size_t> idx(grid.size(), 0);
    for (;;) {
        for (const auto& s : draws) {
            std::vector<std::pair<std::string, std::string>> v;
            for (std::size_t g = 0; g < grid.size(); ++g) v.emplace_back(grid[g].first, grid[g].second[idx[g]]);
            v.insert(v.end(), s.begin(), s.end());
            out.push_back(point(std::move(v)));
        }
        std::size_t g = grid.size();
        while (g > 0 && ++idx[g - 1] == grid[g - 1].second.size()) idx[--g] = 0;
        if (g == 0) break;
    }
    return out;
}

}  // namespace orbvp
