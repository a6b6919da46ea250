#include "tlm/energy_table.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace orbvp {
namespace {

std::string where(const std::string& file, int line, const std::string& key) {
    return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + (key.empty() ? "" : ": key '" + key + "'");
}

int line_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

double non_negative(const YAML::Node& n, const std::string& file, const std::string& key) {
    double v = 0.0;
    try {
        if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
        v = n.as<double>();
    } catch (const YAML::BadConversion&) {
        throw TechnologyFileError(file, line_of(n), key, "expected a number");
    }
    if (!std::isfinite(v) || v < 0.0) throw TechnologyFileError(file, line_of(n), key, "expected a number >= 0");
    return v;
}

}  // namespace

TechnologyFileError::TechnologyFileError(const std::string& file, int line, const std::string& key,
                                         const std::string& what)
    : std::runtime_error("technology file " + where(file, line, key) + ": " + what),
      file_(file),
      line_(line),
      key_(key) {}

EnergyTable EnergyTable::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw TechnologyFileError(path, 0, "", "cannot open file");
    std::stringstream ss;
    ss << in.rdbuf();
    return parse(ss.str(), path);
}

EnergyTable EnergyTable::parse(const std::string& yaml_text, const std::string& source) {
    YAML::Node root;
    try {
        root = YAML::Load(yaml_text);
    } catch (const YAML::ParserException& e) {
        throw TechnologyFileError(source, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    }
    if (!root.IsMap()) throw TechnologyFileError(source, line_of(root), "", "expected a mapping at top level");
    EnergyTable t;
    t.source_ = source;
    if (const YAML::Node tech = root["technology"]) t.technology_ = tech.as<std::string>("");
    const YAML::Node blocks = root["blocks"];
    if (!blocks) throw TechnologyFileError(source, 0, "blocks", "missing");
    if (!blocks.IsMap()) throw TechnologyFileError(source, line_of(blocks), "blocks", "expected a mapping of blocks");
    for (const auto& b : blocks) {
        const std::string bname = b.first.as<std::string>();
        const std::string bkey = "blocks." + bname;
        if (!b.second.IsMap()) throw TechnologyFileError(source, line_of(b.second), bkey, "expected a mapping");
        BlockEnergy& be = t.blocks_[bname];
        for (const auto& kv : b.second) {
            const std::string key = kv.first.as<std::string>();
            const std::string full = bkey + "." + key;
            if (key == "static_mw") {
                be.static_mw = non_negative(kv.second, source, full);
            } else if (key == "events") {
                if (!kv.second.IsMap())
                    throw TechnologyFileError(source, line_of(kv.second), full, "expected event: pJ pairs");
                for (const auto& ev : kv.second) {
                    const std::string ename = ev.first.as<std::string>();
                    be.event_pj[ename] = non_negative(ev.second, source, full + "." + ename);
                }
            } else if (key != "resources" && key != "description") {
                throw TechnologyFileError(source, line_of(kv.first), full,
                                          "unknown key (expected static_mw, events, resources, description)");
            }
        }
    }
    return t;
}

void EnergyTable::set_static_mw(const std::string& block, double mw) { blocks_[block].static_mw = mw; }

void EnergyTable::set_event_pj(const std::string& block, const std::string& event, double pj) {
    blocks_[block].event_pj[event] = pj;
}

const BlockEnergy& EnergyTable::block(const std::string& name) const {
    const auto it = blocks_.find(name);
    if (it == blocks_.end())
        throw std::out_of_range("energy table " + source_ + ": no block '" + name + "'");
    return it->second;
}

std::vector<std::string> EnergyTable::block_names() const {
    std::vector<std::string> out;
    for (const auto& kv : blocks_) out.push_back(kv.first);
    return out;
}

}  // namespace orbvp
