#include "tlm/technology.hpp"

#include "tlm/config/input_file.hpp"
#include "tlm/yaml_checks.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

namespace orbvp {
namespace {

// The coefficients a technology file gives, which are lists, and their ranges. A key here that
// the file lacks, or a key in the file that is not here, is an error: a silent default would
// hide a missing cost. A coefficient something divides by has a positive minimum; those counted
// in whole units (bits, DSP widths, M20K modes) are integers; and no coefficient is so large that
// the resources computed from it leave the range of a 64-bit count.
struct KeySpec {
    const char* key;
    bool list = false;
    double min = 0, max = 1e9;
    bool integer = false;
};
constexpr double kMaxHz = 1e12;
constexpr KeySpec kSchema[] = {
    {"device.max_clock_hz", false, 1, kMaxHz},
    {"device.static_w"},
    {"device.aluts", false, 1, 1e9},  // a block's static power is its share of the device's area
    {"device.m20k_blocks"},
    {"device.dsps"},
    {"area.m20k_in_aluts"},
    {"area.dsp_in_aluts"},
    {"logic.aluts_per_adder_bit"},
    {"logic.mux_inputs_per_alut", false, 2, 64},  // an N:1 tree of k:1 LUTs: (N-1)/(k-1) of them
    {"logic.toggle_rate", false, 0, 1},
    {"logic.alut_toggle_pj"},
    {"logic.register_toggle_pj"},
    {"dsp.max_width", false, 1, 1024, true},  // a multiplier takes ceil(width / max_width) DSPs a side
    {"dsp.multiply_pj"},
    {"m20k.bits", false, 1, 1 << 30, true},
    {"m20k.widths", true, 1, 1 << 16, true},
    {"m20k.depths", true, 1, 1 << 24, true},
    {"m20k.access_pj"},
    {"m20k.bit_pj"},
    {"clock.register_pj"},
    {"clock.m20k_pj"},
    {"clock.dsp_pj"},
    {"io.pj_per_byte"},
    {"ddr.pj_per_byte"},
    {"ddr.pj_per_transaction"},
    {"ddr.background_w"},
    {"l2.pj_per_byte"},
    {"cpu.krait.active_w"},
    {"cpu.krait.idle_w"},
    {"cpu.krait.nominal_hz", false, 1, kMaxHz},  // the core's power scales by clock / nominal_hz
    {"cpu.core_i5.active_w"},
    {"cpu.core_i5.idle_w"},
    {"cpu.core_i5.nominal_hz", false, 1, kMaxHz},
};

std::string shown(double v) {
    std::ostringstream os;
    os.precision(12);
    os << v;
    return os.str();
}

const KeySpec* spec_of(const std::string& key) {
    for (const KeySpec& s : kSchema)
        if (key == s.key) return &s;
    return nullptr;
}

double number(const YAML::Node& n, const std::string& file, const KeySpec& s) {
    double v = 0;
    try {
        if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
        v = n.as<double>();
    } catch (const YAML::BadConversion&) {
        throw TechnologyFileError(file, yaml_line(n), s.key, "expected a number");
    }
    if (!std::isfinite(v))
        throw TechnologyFileError(file, yaml_line(n), s.key, "expected a finite number, not " + n.Scalar());
    if (v < 0)
        throw TechnologyFileError(file, yaml_line(n), s.key, "expected a number >= 0 (a cost cannot be negative)");
    if (v < s.min || v > s.max || (s.integer && v != std::floor(v)))
        throw TechnologyFileError(file, yaml_line(n), s.key,
                                  "expected " + std::string(s.integer ? "an integer" : "a number") + " in [" +
                                      shown(s.min) + ", " + shown(s.max) + "]" +
                                      (s.min > 0 ? " (orbvp divides by it)" : ""));
    return v;
}

Technology::Coefficient entry(const YAML::Node& n, const std::string& file, const KeySpec& s) {
    const std::string key = s.key;
    if (!n.IsMap())
        throw TechnologyFileError(file, yaml_line(n), key,
                                  "expected {value: ..., source: ...} or {value: ..., assumption: ...}");
    Technology::Coefficient c;
    c.line = yaml_line(n);
    bool has_value = false;
    for (const auto& kv : n) {
        const std::string f = kv.first.as<std::string>();
        if (f == "value") {
            has_value = true;
            if (s.list) {
                if (!kv.second.IsSequence() || kv.second.size() == 0)
                    throw TechnologyFileError(file, yaml_line(kv.second), key, "expected a list of numbers");
                for (const auto& v : kv.second) c.values.push_back(number(v, file, s));
            } else {
                c.values.push_back(number(kv.second, file, s));
            }
        } else if (f == "source" || f == "assumption") {
            if (!c.provenance.empty())
                throw TechnologyFileError(file, yaml_line(kv.first), key,
                                          "give either a source or an assumption, not both");
            c.provenance = kv.second.as<std::string>("");
            c.assumption = f == "assumption";
            if (c.provenance.empty())
                throw TechnologyFileError(file, yaml_line(kv.second), key + "." + f, "expected a non-empty text");
        } else if (f == "range" && !s.list) {
            const YAML::Node& r = kv.second;
            const char* expected = "expected {low: L, high: H}, numbers of the key's range with low <= high";
            if (!r.IsMap() || r.size() != 2 || !r["low"] || !r["high"])
                throw TechnologyFileError(file, yaml_line(kv.second), key + ".range", expected);
            c.low = number(r["low"], file, s);
            c.high = number(r["high"], file, s);
            if (c.low > c.high) throw TechnologyFileError(file, yaml_line(kv.second), key + ".range", expected);
            c.ranged = true;
        } else {
            throw TechnologyFileError(file, yaml_line(kv.first), key + "." + f,
                                      "unknown field (expected value, source, assumption, range)");
        }
    }
    if (!has_value) throw TechnologyFileError(file, yaml_line(n), key, "missing value");
    if (c.ranged && (c.values[0] < c.low || c.values[0] > c.high))
        throw TechnologyFileError(file, yaml_line(n), key + ".range", "expected low <= value <= high");
    if (c.provenance.empty())
        throw TechnologyFileError(file, yaml_line(n), key,
                                  "missing source (say where the value comes from, or mark it `assumption:` with the "
                                  "reasoning)");
    return c;
}

}  // namespace

TechnologyFileError::TechnologyFileError(const std::string& file, int line, const std::string& key,
                                         const std::string& what)
    : std::runtime_error("technology file " + file + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                         (key.empty() ? "" : ": key '" + key + "'") + ": " + what) {}

Technology Technology::load(const std::string& path) {
    std::string text;
    try {
        text = read_input_file(path, "file", kMaxYamlBytes);
    } catch (const FileError& e) {
        throw TechnologyFileError(e.file, e.line, e.key, e.problem);
    }
    return parse(text, path);
}

Technology Technology::parse(const std::string& text, const std::string& file) {
    YAML::Node root;
    try {
        root = parse_yaml(text, file);
    } catch (const FileError& e) {
        throw TechnologyFileError(e.file, e.line, e.key, e.problem);
    }
    if (!root.IsMap()) throw TechnologyFileError(file, yaml_line(root), "", "expected a mapping of groups");
    Technology t;
    t.file_ = file;
    for (const auto& g : root) {
        const std::string group = g.first.as<std::string>();
        if (group == "technology") {
            t.name_ = g.second.as<std::string>("");
            continue;
        }
        if (!g.second.IsMap())
            throw TechnologyFileError(file, yaml_line(g.second), group, "expected a group of coefficients");
        for (const auto& kv : g.second) {
            // Nested groups (cpu.krait.active_w) flatten to dotted keys.
            std::vector<std::pair<std::string, YAML::Node>> todo{{group + "." + kv.first.as<std::string>(), kv.second}};
            while (!todo.empty()) {
                auto [key, node] = todo.back();
                todo.pop_back();
                if (!spec_of(key) && node.IsMap() && !node["value"]) {
                    for (const auto& sub : node) todo.push_back({key + "." + sub.first.as<std::string>(), sub.second});
                    continue;
                }
                const KeySpec* s = spec_of(key);
                if (!s) throw TechnologyFileError(file, yaml_line(node), key, "unknown key");
                if (t.coefficients_.count(key)) throw TechnologyFileError(file, yaml_line(node), key, "given twice");
                t.coefficients_[key] = entry(node, file, *s);
            }
        }
    }
    for (const KeySpec& s : kSchema)
        if (!t.coefficients_.count(s.key)) throw TechnologyFileError(file, 0, s.key, "missing");
    const Coefficient& widths = t.coefficients_["m20k.widths"];
    const Coefficient& depths = t.coefficients_["m20k.depths"];
    if (widths.values.size() != depths.values.size())  // mode i is widths[i] x depths[i]
        throw TechnologyFileError(file, depths.line, "m20k.depths",
                                  std::to_string(depths.values.size()) + " depths for " +
                                      std::to_string(widths.values.size()) +
                                      " widths: expected one depth per width of m20k.widths");
    return t;
}

const Technology::Coefficient& Technology::at(const std::string& key) const {
    const auto it = coefficients_.find(key);
    if (it == coefficients_.end()) throw TechnologyFileError(file_, 0, key, "no such coefficient");
    return it->second;
}

double Technology::operator()(const std::string& key) const { return at(key).values.front(); }

const std::vector<double>& Technology::list(const std::string& key) const { return at(key).values; }

nlohmann::json Technology::to_json() const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, c] : coefficients_) {
        nlohmann::json v =
            c.values.size() == 1 && !spec_of(key)->list ? nlohmann::json(c.values.front()) : nlohmann::json(c.values);
        out[key] = {{"value", v}, {c.assumption ? "assumption" : "source", c.provenance}};
    }
    return out;
}

}  // namespace orbvp
