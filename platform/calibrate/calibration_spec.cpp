#include "platform/calibrate/calibration_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <yaml-cpp/yaml.h>

#include "platform/config/scenario.hpp"
#include "platform/config/yaml_file.hpp"
#include "platform/soc/soc_config.hpp"
#include "tlm/yaml_checks.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

std::string at(const std::string& path, const YAML::Node& n, const std::string& key) {
    return path + ":" + std::to_string(yaml_line(n)) + ": " + key;
}

const std::vector<std::string> kResourceFields = {"aluts",       "registers",  "dsps",
                                                  "m20k_blocks", "bram_bytes", "m20k_bytes"};

// summary key, resources.total.FIELD or resources.blocks.BLOCK.FIELD (the block is checked
// against the first report).
bool known_figure(const std::string& key) {
    const auto& s = summary_figures();
    if (std::find(s.begin(), s.end(), key) != s.end()) return true;
    const auto field_ok = [&](const std::string& f) {
        return std::find(kResourceFields.begin(), kResourceFields.end(), f) != kResourceFields.end();
    };
    if (key.rfind("resources.total.", 0) == 0) return field_ok(key.substr(16));
    if (key.rfind("resources.blocks.", 0) == 0) {
        const std::string rest = key.substr(17);
        const std::size_t dot = rest.find('.');
        return dot != std::string::npos && dot > 0 && field_ok(rest.substr(dot + 1));
    }
    return false;
}

}  // namespace

const std::vector<std::string>& summary_figures() {
    static const std::vector<std::string> keys = {"latency_ms",
                                                  "throughput_fps",
                                                  "sustained_fps",
                                                  "energy_per_frame_mj",
                                                  "energy_per_frame_camera_rate_mj",
                                                  "accelerator_energy_per_frame_mj",
                                                  "dynamic_energy_per_frame_mj",
                                                  "avg_power_w",
                                                  "camera_rate_power_w",
                                                  "peak_power_w",
                                                  "static_power_w",
                                                  "clocked_power_w",
                                                  "features_per_frame",
                                                  "cpu_active_ms"};
    return keys;
}

CalibrationSpec load_calibration_spec(const std::string& path) {
    CalibrationSpec spec;
    spec.path = path;
    const YAML::Node root = load_yaml_file(path, "calibration spec");
    if (!root.IsMap()) throw ParamError(path + ": expected a mapping with scenario, fit and measurements");
    YAML::Node fit, meas;
    bool has_fit = false, has_meas = false;
    for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        if (key == "scenario") {
            if (!kv.second.IsScalar()) throw ParamError(at(path, kv.first, "scenario") + ": expected a path");
            spec.scenario = (fs::path(path).parent_path() / kv.second.as<std::string>()).string();
        } else if (key == "fit") {
            fit = kv.second;
            has_fit = true;
            if (!fit.IsMap() || fit.size() == 0)
                throw ParamError(at(path, kv.first, "fit") + ": expected a mapping of parameter: {min, max}");
        } else if (key == "measurements") {
            meas = kv.second;
            has_meas = true;
            if (!meas.IsSequence() || meas.size() == 0)
                throw ParamError(at(path, kv.first, "measurements") + ": expected a list");
        } else if (key == "max_condition") {
            spec.max_condition = yaml_number(path, kv.second, key);
            if (spec.max_condition <= 1) throw ParamError(at(path, kv.second, key) + ": expected a number > 1");
        } else if (key != "description") {
            throw ParamError(at(path, kv.first, key) +
                             ": unknown key (expected scenario, fit, measurements, max_condition, description)");
        }
    }
    if (spec.scenario.empty()) throw ParamError(path + ": no 'scenario'");
    if (!has_fit) throw ParamError(path + ": no 'fit'");
    if (!has_meas) throw ParamError(path + ": no 'measurements'");
    const Scenario sc = load_scenario(spec.scenario, {}, &SocConfig::declare);  // its own errors name its file

    std::set<std::string> fitted;
    for (const auto& kv : fit) {
        FitParameter f;
        f.key = kv.first.as<std::string>();
        f.line = yaml_line(kv.first);
        const std::string where = at(path, kv.first, "fit." + f.key);
        if (!sc.params.has(f.key)) throw ParamError(where + ": unknown parameter (orbvp params lists them)");
        const ParamSet::Spec& ps = sc.params.spec(f.key);
        if (ps.kind != ParamSet::Kind::Int && ps.kind != ParamSet::Kind::Real)
            throw ParamError(where + ": only numeric parameters can be fitted");
        f.integer = ps.kind == ParamSet::Kind::Int;
        // `key: range`: the bounds are the plausible range the scenario declares for it, the
        // one `orbvp uncertainty` samples (its uncertainty.json lists it under assumptions).
        const bool ranged = kv.second.IsScalar() && kv.second.as<std::string>() == "range";
        if (ranged && (!ps.ranged || ps.low >= ps.high))
            throw ParamError(where + ": range: no plausible range of nonzero width (give {min, max})");
        if (!ranged && !kv.second.IsMap())
            throw ParamError(where + ": expected {min: ..., max: ..., start: ...} or range");
        bool has_min = ranged, has_max = ranged, has_start = false;
        if (ranged) f.min = ps.low, f.max = ps.high;
        for (const auto& b : ranged ? YAML::Node(YAML::NodeType::Map) : kv.second) {
            const std::string bk = b.first.as<std::string>();
            const double v = yaml_number(path, b.second, "fit." + f.key + "." + bk);
            if (bk == "min") f.min = v, has_min = true;
            else if (bk == "max") f.max = v, has_max = true;
            else if (bk == "start") f.start = v, has_start = true;
            else
                throw ParamError(at(path, b.first, "fit." + f.key + "." + bk) +
                                 ": unknown key (expected min, max, start)");
        }
        if (!has_min || !has_max) throw ParamError(where + ": expected both min and max");
        if (f.min >= f.max)
            throw ParamError(where + ": bounds reversed or empty (min " + std::to_string(f.min) + " >= max " +
                             std::to_string(f.max) + ")");
        if (f.min < ps.min || f.max > ps.max)
            throw ParamError(where + ": bounds outside the parameter's range " + std::to_string(ps.min) + " .. " +
                             std::to_string(ps.max));
        if (!has_start) {
            const double v = std::stod(ps.value);
            f.start = v > f.min && v < f.max ? v : 0.5 * (f.min + f.max);
        }
        if (f.start < f.min || f.start > f.max) throw ParamError(where + ".start: outside [min, max]");
        fitted.insert(f.key);
        spec.fit.push_back(f);
    }

    std::set<std::string> names;
    for (const auto& m : meas) {
        Measurement out;
        out.line = yaml_line(m);
        if (!m.IsMap()) throw ParamError(path + ":" + std::to_string(out.line) + ": a measurement: expected a mapping");
        for (const auto& kv : m) {
            const std::string key = kv.first.as<std::string>();
            const std::string where = at(path, kv.first, key);
            if (key == "name") {
                out.name = kv.second.as<std::string>("");
                if (out.name.empty() || !names.insert(out.name).second)
                    throw ParamError(where + ": expected a name no other measurement has");
            } else if (key == "set") {
                if (!kv.second.IsMap()) throw ParamError(where + ": expected a mapping of parameter: value");
                ParamSet check = sc.params;
                for (const auto& s : kv.second) {
                    const std::string sk = s.first.as<std::string>();
                    if (fitted.count(sk))
                        throw ParamError(at(path, s.first, "set." + sk) +
                                         ": is being fitted; a measurement cannot fix it");
                    if (!s.second.IsScalar())
                        throw ParamError(at(path, s.first, "set." + sk) + ": expected a single value");
                    check.set(sk, s.second.as<std::string>(),
                              at(path, s.first, "set." + sk));  // unknown key or bad value
                    out.sets.push_back(sk + "=" + s.second.as<std::string>());
                }
            } else if (key == "check") {
                if (!kv.second.IsMap()) throw ParamError(where + ": expected a mapping of figure: measured value");
                for (const auto& c : kv.second) {
                    const std::string ck = c.first.as<std::string>();
                    if (!known_figure(ck))
                        throw ParamError(at(path, c.first, "check." + ck) + ": no report has this figure");
                    const double v = yaml_number(path, c.second, "check." + ck);
                    if (v == 0)
                        throw ParamError(at(path, c.first, "check." + ck) + ": expected a non-zero measured value");
                    out.figures.push_back({ck, v, yaml_line(c.first), true});
                }
            } else {
                if (!known_figure(key))
                    throw ParamError(where +
                                     ": no report has this figure (expected a key of report.json's summary, e.g. "
                                     "latency_ms, "
                                     "or resources.total.FIELD / resources.blocks.BLOCK.FIELD)");
                const double v = yaml_number(path, kv.second, key);
                if (v == 0) throw ParamError(where + ": expected a non-zero measured value (residuals are relative)");
                out.figures.push_back({key, v, yaml_line(kv.first)});
            }
        }
        if (out.name.empty())
            throw ParamError(path + ":" + std::to_string(out.line) + ": a measurement without a name");
        if (out.figures.empty())
            throw ParamError(path + ":" + std::to_string(out.line) + ": measurement '" + out.name +
                             "' measures nothing");
        spec.measurements.push_back(std::move(out));
    }
    return spec;
}

}  // namespace orbvp
