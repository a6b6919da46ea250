#include "tlm/technology.hpp"

#include "tlm/yaml_checks.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace orbvp {
namespace {

// The coefficients a technology file gives, and which are lists. A key here that the file
// lacks, or a key in the file that is not here, is an error: a silent default would hide a
// missing cost.
struct KeySpec {
    const char* key;
    bool list;
};
constexpr KeySpec kSchema[] = {
    {"device.max_clock_hz", false},     {"device.static_w", false},          {"device.aluts", false},
    {"device.m20k_blocks", false},      {"device.dsps", false},              {"area.m20k_in_aluts", false},
    {"area.dsp_in_aluts", false},       {"logic.aluts_per_adder_bit", false}, {"logic.mux_inputs_per_alut", false},
    {"logic.toggle_rate", false},       {"logic.alut_toggle_pj", false},     {"logic.register_toggle_pj", false},
    {"dsp.max_width", false},           {"dsp.multiply_pj", false},          {"m20k.bits", false},
    {"m20k.widths", true},              {"m20k.depths", true},              {"m20k.access_pj", false},           {"m20k.bit_pj", false},
    {"clock.register_pj", false},       {"clock.m20k_pj", false},            {"clock.dsp_pj", false},
    {"io.pj_per_byte", false},          {"ddr.pj_per_byte", false},          {"ddr.pj_per_transaction", false},
    {"ddr.background_w", false},        {"l2.pj_per_byte", false},           {"cpu.krait.active_w", false},       {"cpu.krait.idle_w", false},
    {"cpu.krait.nominal_hz", false},    {"cpu.core_i5.active_w", false},     {"cpu.core_i5.idle_w", false},
    {"cpu.core_i5.nominal_hz", false},
};

const KeySpec* spec_of(const std::string& key) {
    for (const KeySpec& s : kSchema)
        if (key == s.key) return &s;
    return nullptr;
}

double number(const YAML::Node& n, const std::string& file, const std::string& key) {
    double v = 0;
    try {
        if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
        v = n.as<double>();
    } catch (const YAML::BadConversion&) {
        throw TechnologyFileError(file, yaml_line(n), key, "expected a number");
    }
    if (!std::isfinite(v) || v < 0) throw TechnologyFileError(file, yaml_line(n), key, "expected a number >= 0 (a cost cannot be negative)");
    return v;
}

Technology::Coefficient entry(const YAML::Node& n, const std::string& file, const std::string& key, bool list) {
    if (!n.IsMap())
        throw TechnologyFileError(file, yaml_line(n), key, "expected {value: ..., source: ...} or {value: ..., assumption: ...}");
    Technology::Coefficient c;
    bool has_value = false;
    for (const auto& kv : n) {
        const std::string f = kv.first.as<std::string>();
        if (f == "value") {
            has_value = true;
            if (list) {
                if (!kv.second.IsSequence() || kv.second.size() == 0)
                    throw TechnologyFileError(file, yaml_line(kv.second), key, "expected a list of numbers");
                for (const auto& v : kv.second) c.values.push_back(number(v, file, key));
            } else {
                c.values.push_back(number(kv.second, file, key));
            }
        } else if (f == "source" || f == "assumption") {
            if (!c.provenance.empty())
                throw TechnologyFileError(file, yaml_line(kv.first), key, "give either a source or an assumption, not both");
            c.provenance = kv.second.as<std::string>("");
            c.assumption = f == "assumption";
            if (c.provenance.empty())
                throw TechnologyFileError(file, yaml_line(kv.second), key + "." + f, "expected a non-empty text");
        } else {
            throw TechnologyFileError(file, yaml_line(kv.first), key + "." + f, "unknown field (expected value, source, assumption)");
        }
    }
    if (!has_value) throw TechnologyFileError(file, yaml_line(n), key, "missing value");
    if (c.provenance.empty())
        throw TechnologyFileError(file, yaml_line(n), key, "missing source (say where the value comes from, or mark it `assumption:` with the reasoning)");
    return c;
}

}  // namespace

TechnologyFileError::TechnologyFileError(const std::string& file, int line, const std::string& key, const std::string& what)
    : std::runtime_error("technology file " + file + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                         (key.empty() ? "" : ": key '" + key + "'") + ": " + what) {}

Technology Technology::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw TechnologyFileError(path, 0, "", "cannot open file");
    std::stringstream ss;
    ss << in.rdbuf();
    return parse(ss.str(), path);
}

Technology Technology::parse(const std::string& text, const std::string& file) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw TechnologyFileError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    }
    if (const auto p = find_key_problem(root)) throw TechnologyFileError(file, p->line, p->key, p->what);
    if (!root.IsMap()) throw TechnologyFileError(file, yaml_line(root), "", "expected a mapping of groups");
    Technology t;
    t.file_ = file;
    for (const auto& g : root) {
        const std::string group = g.first.as<std::string>();
        if (group == "technology") {
            t.name_ = g.second.as<std::string>("");
            continue;
        }
        if (!g.second.IsMap()) throw TechnologyFileError(file, yaml_line(g.second), group, "expected a group of coefficients");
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
                t.coefficients_[key] = entry(node, file, key, s->list);
            }
        }
    }
    for (const KeySpec& s : kSchema)
        if (!t.coefficients_.count(s.key)) throw TechnologyFileError(file, 0, s.key, "missing");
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
        nlohmann::json v = c.values.size() == 1 && !spec_of(key)->list ? nlohmann::json(c.values.front()) : nlohmann::json(c.values);
        out[key] = {{"value", v}, {c.assumption ? "assumption" : "source", c.provenance}};
    }
    return out;
}

}  // namespace orbvp
