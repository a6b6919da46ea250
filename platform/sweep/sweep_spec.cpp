#include "platform/sweep/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <yaml-cpp/yaml.h>

#include "platform/config/scenario.hpp"
#include "platform/config/yaml_file.hpp"
#include "platform/soc/soc_config.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;

const std::vector<std::string>& sweep_figures() {
    static const std::vector<std::string> f{"latency_ms",  "throughput_fps", "sustained_fps",     "energy_per_frame_mj",
                                            "avg_power_w", "aluts",          "registers",         "bram_bytes",
                                            "dsps",        "skipped_frames", "features_per_frame"};
    return f;
}

bool figure_is_maximized(const std::string& f) {
    return f == "throughput_fps" || f == "sustained_fps" || f == "features_per_frame";
}

namespace {

std::string at(const std::string& path, const YAML::Node& n) { return path + ":" + std::to_string(n.Mark().line + 1); }

std::string format_number(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.12g", v);
    return b;
}

// FNV-1a, 64 bits: a stable key for a point's folder (std::hash may differ between builds).
std::string fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char b[20];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}

// A value as results.csv shows it and --set passes it: the parameter's canonical text, with
// reals at 12 significant digits (1.1, not 1.1000000000000001).
std::string shown(const ParamSet::Spec& s) {
    return s.kind == ParamSet::Kind::Real ? format_number(std::strtod(s.value.c_str(), nullptr)) : s.value;
}

ParamSet declared() {
    ParamSet p;
    SocConfig::declare(p);
    return p;
}

void check_key(const ParamSet& p, const std::string& key, const std::string& where) {
    if (!p.has(key)) {
        try {
            p.spec(key);
        } catch (const ParamError& e) {
            throw ParamError(where + ": " + e.what());
        }
    }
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
    const ParamSet p = declared();
    std::mt19937_64 rng(seed);
    std::vector<std::vector<std::pair<std::string, std::string>>> draws(1);
    if (samples > 0) {
        draws.clear();
        for (int i = 0; i < samples; ++i) {
            std::vector<std::pair<std::string, std::string>> s;
            for (const auto& [k, r] : ranges) {
                const double u = double(rng() >> 11) * 0x1.0p-53;
                if (p.spec(k).kind == ParamSet::Kind::Int) {
                    const long long lo = std::llround(r.first), hi = std::llround(r.second);
                    s.emplace_back(
                        k, std::to_string(lo + std::min<long long>(hi - lo, (long long)(u * double(hi - lo + 1)))));
                } else {
                    s.emplace_back(k, format_number(r.first + u * (r.second - r.first)));
                }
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

SweepSpec load_sweep_spec(const std::string& path) {
    SweepSpec s;
    s.path = path;
    const YAML::Node root = load_yaml_file(path, "sweep spec file");
    if (!root.IsMap()) throw ParamError(path + ": expected a mapping with 'scenario' and 'grid', 'random' or 'find'");
    ParamSet params = declared();  // each value is set into it once, to check it against its range
    std::string grid_at, random_at;
    // The points named so far, checked as each axis and the samples are read: the values kept
    // until a spec is refused stay under twice the cap.
    const auto check_points = [&] {
        double points = std::max(1, s.samples);
        std::string factors = s.samples > 0 ? std::to_string(s.samples) + " samples" : "";
        for (const auto& [k, values] : s.grid) {
            points *= double(values.size());
            factors += (factors.empty() ? "" : " x ") + std::to_string(values.size()) + " " + k;
        }
        if (points > double(kMaxSweepPoints))
            throw ParamError((grid_at.empty() ? random_at : grid_at) + ": " + format_number(points) + " points (" +
                             factors + "); a sweep runs at most " + std::to_string(kMaxSweepPoints));
    };
    const fs::path dir = fs::path(path).parent_path();
    bool have_random = false;
    for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        const YAML::Node& v = kv.second;
        const std::string where = at(path, kv.first);
        if (key == "scenario") {
            if (!v.IsScalar()) throw ParamError(where + ": scenario: expected a path");
            s.scenario = (dir / v.as<std::string>()).lexically_normal().string();
            if (const std::string why = input_file_problem(s.scenario, "file"); !why.empty())
                throw ParamError(where + ": scenario: '" + s.scenario + "': " + why);
        } else if (key == "set") {
            if (!v.IsMap()) throw ParamError(where + ": set: expected a mapping of key: value");
            for (const auto& p : v) {
                const std::string k = p.first.as<std::string>();
                check_key(params, k, at(path, p.first) + ": set");
                if (!p.second.IsScalar())
                    throw ParamError(at(path, p.first) + ": set." + k + ": expected a single value");
                params.set(k, p.second.Scalar(), at(path, p.second) + ": set." + k);
                s.fixed.emplace_back(k, p.second.as<std::string>());
            }
        } else if (key == "grid") {
            if (!v.IsMap() || v.size() == 0)
                throw ParamError(where + ": grid: expected a mapping of parameter: values");
            grid_at = where;
            for (const auto& g : v) {
                const std::string k = g.first.as<std::string>();
                const std::string gw = at(path, g.first);
                check_key(params, k, gw + ": grid");
                std::vector<std::string> values;
                if (g.second.IsSequence()) {
                    for (const auto& x : g.second) {
                        if (!x.IsScalar()) throw ParamError(at(path, x) + ": grid." + k + ": expected single values");
                        params.set(k, x.Scalar(), at(path, x) + ": grid." + k);
                        values.push_back(x.as<std::string>());
                    }
                } else if (g.second.IsMap()) {
                    double from = NAN, to = NAN, step = NAN;
                    for (const auto& f : g.second) {
                        const std::string fk = f.first.as<std::string>();
                        if (fk == "from") from = yaml_number(path, f.second, "grid." + k + ".from");
                        else if (fk == "to") to = yaml_number(path, f.second, "grid." + k + ".to");
                        else if (fk == "step") step = yaml_number(path, f.second, "grid." + k + ".step");
                        else
                            throw ParamError(at(path, f.first) + ": unknown key 'grid." + k + "." + fk +
                                             "' (expected from, to, step)");
                    }
                    if (std::isnan(from) || std::isnan(to) || std::isnan(step))
                        throw ParamError(gw + ": grid." + k + ": expected from, to and step");
                    if (step <= 0) throw ParamError(gw + ": grid." + k + ".step: expected a positive number");
                    if (from > to)
                        throw ParamError(gw + ": grid." + k + ": bounds reversed (from " + format_number(from) +
                                         " > to " + format_number(to) + ")");
                    const double count = std::floor((to - from) / step + 1e-9) + 1;
                    if (count > double(kMaxSweepPoints))
                        throw ParamError(gw + ": grid." + k + ": " + format_number(count) +
                                         " values; a sweep runs at most " + std::to_string(kMaxSweepPoints) +
                                         " points");
                    for (long i = 0; i < long(count); ++i) values.push_back(format_number(from + double(i) * step));
                    params.set(k, values.front(), gw + ": grid." + k + ".from");
                    params.set(k, values.back(), gw + ": grid." + k + ".to");
                } else {
                    throw ParamError(gw + ": grid." + k + ": expected a list of values or {from, to, step}");
                }
                if (values.empty()) throw ParamError(gw + ": grid." + k + ": empty list of values");
                s.grid.emplace_back(k, std::move(values));
                check_points();
            }
        } else if (key == "random") {
            if (!v.IsMap()) throw ParamError(where + ": random: expected {samples, seed, ranges}");
            have_random = true;
            random_at = where;
            bool have_samples = false;
            for (const auto& r : v) {
                const std::string rk = r.first.as<std::string>();
                const std::string rw = at(path, r.first);
                if (rk == "samples" || rk == "seed") {
                    const double x = yaml_number(path, r.second, "random." + rk);
                    if (x < (rk == "samples" ? 1 : 0) || x != std::floor(x) || x > 1e9)
                        throw ParamError(rw + ": random." + rk + ": expected a " +
                                         (rk == "samples" ? "positive" : "non-negative") + " integer");
                    if (rk == "samples" && x > double(kMaxSweepPoints))
                        throw ParamError(rw + ": random.samples: " + format_number(x) +
                                         " samples; a sweep runs at most " + std::to_string(kMaxSweepPoints) +
                                         " points");
                    if (rk == "samples") {
                        s.samples = int(x);
                        have_samples = true;
                    } else {
                        s.seed = std::uint64_t(x);
                    }
                } else if (rk == "ranges") {
                    if (!r.second.IsMap() || r.second.size() == 0)
                        throw ParamError(rw + ": random.ranges: expected a mapping of parameter: [low, high]");
                    for (const auto& g : r.second) {
                        const std::string k = g.first.as<std::string>();
                        const std::string gw = at(path, g.first);
                        check_key(params, k, gw + ": random.ranges");
                        const auto kind = params.spec(k).kind;
                        if (kind != ParamSet::Kind::Int && kind != ParamSet::Kind::Real)
                            throw ParamError(gw + ": random.ranges." + k + ": not a numeric parameter");
                        if (!g.second.IsSequence() || g.second.size() != 2)
                            throw ParamError(gw + ": random.ranges." + k + ": expected [low, high]");
                        const double lo = yaml_number(path, g.second[0], "random.ranges." + k);
                        const double hi = yaml_number(path, g.second[1], "random.ranges." + k);
                        if (lo > hi)
                            throw ParamError(gw + ": random.ranges." + k + ": bounds reversed (" + format_number(lo) +
                                             " > " + format_number(hi) + ")");
                        if (lo < params.spec(k).min || hi > params.spec(k).max)
                            throw ParamError(gw + ": random.ranges." + k + ": [" + format_number(lo) + ", " +
                                             format_number(hi) + "] outside the parameter's range [" +
                                             format_number(params.spec(k).min) + ", " +
                                             format_number(params.spec(k).max) + "]");
                        s.ranges.emplace_back(k, std::make_pair(lo, hi));
                    }
                } else {
                    throw ParamError(rw + ": unknown key 'random." + rk + "' (expected samples, seed, ranges)");
                }
            }
            if (!have_samples || s.ranges.empty()) throw ParamError(where + ": random: expected samples and ranges");
            check_points();
        } else if (key == "objectives") {
            if (!v.IsSequence() || v.size() == 0) throw ParamError(where + ": objectives: expected a list of figures");
            for (const auto& o : v) {
                const std::string f = yaml_text(path, o, "objectives");
                bool known = false;
                for (const auto& k : sweep_figures()) known = known || k == f;
                if (!known) throw ParamError(at(path, o) + ": objectives: unknown figure '" + f + "'");
                s.objectives.push_back(f);
            }
        } else if (key == "find") {
            if (!v.IsMap()) throw ParamError(where + ": find: expected {parameter, min, max, tolerance, require}");
            std::string parameter, require;
            double lo = NAN, hi = NAN, tol = NAN;
            YAML::Node require_node;
            for (const auto& f : v) {
                const std::string fk = f.first.as<std::string>();
                if (fk == "parameter") {
                    parameter = yaml_text(path, f.second, "find.parameter");
                    check_key(params, parameter, at(path, f.second) + ": find.parameter");
                    const auto kind = params.spec(parameter).kind;
                    if (kind != ParamSet::Kind::Int && kind != ParamSet::Kind::Real)
                        throw ParamError(at(path, f.second) + ": find.parameter: '" + parameter + "' is not numeric");
                } else if (fk == "min") lo = yaml_number(path, f.second, "find.min");
                else if (fk == "max") hi = yaml_number(path, f.second, "find.max");
                else if (fk == "tolerance") tol = yaml_number(path, f.second, "find.tolerance");
                else if (fk == "require") {
                    require = yaml_text(path, f.second, "find.require");
                    require_node = f.second;
                } else
                    throw ParamError(at(path, f.first) + ": unknown key 'find." + fk +
                                     "' (expected parameter, min, max, tolerance, require)");
            }
            if (parameter.empty() || std::isnan(lo) || std::isnan(hi) || std::isnan(tol) || !require_node)
                throw ParamError(where + ": find: expected parameter, min, max, tolerance and require");
            if (lo >= hi)
                throw ParamError(where + ": find: bounds reversed (min " + format_number(lo) + " >= max " +
                                 format_number(hi) + ")");
            if (tol <= 0) throw ParamError(where + ": find.tolerance: expected a positive number");
            const std::set<std::string> figures(sweep_figures().begin(), sweep_figures().end());
            try {
                s.find = FindSpec{parameter,
                                  lo,
                                  hi,
                                  tol,
                                  params.spec(parameter).kind == ParamSet::Kind::Int,
                                  RequireExpr(require, figures)};
            } catch (const std::invalid_argument& e) {
                throw ParamError(at(path, require_node) + ": find." + e.what());
            }
            if (s.find->integer) s.find->tolerance = std::max(1.0, std::round(tol));
        } else {
            throw ParamError(where + ": unknown key '" + key +
                             "' (expected scenario, set, grid, random, objectives, find)");
        }
    }
    if (s.scenario.empty()) throw ParamError(path + ": no 'scenario'");
    if (s.find && (!s.grid.empty() || have_random))
        throw ParamError(path + ": find: cannot be combined with grid or random");
    if (!s.find && s.grid.empty() && !have_random) throw ParamError(path + ": expected 'grid', 'random' or 'find'");
    for (const auto& k : s.varied_keys())
        for (const auto& [fk, fv] : s.fixed)
            if (k == fk) throw ParamError(path + ": '" + k + "' is both fixed (set) and varied");
    if (s.objectives.empty()) s.objectives = {"latency_ms", "energy_per_frame_mj", "aluts"};
    if (s.find) {  // both ends must be values the parameter accepts
        s.point({{s.find->parameter, format_number(s.find->min)}});
        s.point({{s.find->parameter, format_number(s.find->max)}});
    }
    return s;
}

}  // namespace orbvp
