#include "platform/report/report_figures.hpp"

#include <sstream>
#include <stdexcept>

#include "tlm/config/closest_names.hpp"

namespace orbvp {

extern const char* const kReportSchemaText;  // report_schema_text.cpp, generated

namespace {

std::vector<std::string> split(const std::string& name) {
    std::vector<std::string> parts;
    std::istringstream in(name);
    for (std::string p; std::getline(in, p, '.');) parts.push_back(p);
    return parts;
}

const nlohmann::json& resolved(const nlohmann::json& node) {
    if (!node.contains("$ref")) return node;
    const std::string ref = node.at("$ref").get<std::string>();  // "#/$defs/module"
    return report_schema().at(nlohmann::json::json_pointer(ref.substr(1)));
}

bool has_type(const nlohmann::json& node, const std::string& type) {
    const auto& t = node.value("type", nlohmann::json());
    if (t.is_string()) return t == type;
    if (t.is_array())
        for (const auto& x : t)
            if (x == type) return true;
    return false;
}

bool numeric(const nlohmann::json& node) { return has_type(node, "number") || has_type(node, "integer"); }

// The schema of a report path, or null when the schema has none.
const nlohmann::json* schema_of(const std::vector<std::string>& path) {
    const nlohmann::json* n = &resolved(report_schema());
    for (const auto& part : path) {
        if (n->contains("properties") && n->at("properties").contains(part)) n = &n->at("properties").at(part);
        else if (n->contains("additionalProperties") && n->at("additionalProperties").is_object())
            n = &n->at("additionalProperties");
        else return nullptr;
        n = &resolved(*n);
    }
    return n;
}

// The full path of a name: a short one is summary's, or else resources.total's.
std::vector<std::string> full_path(const std::string& name) {
    if (name.find('.') != std::string::npos) return split(name);
    for (const std::vector<std::string>& p :
         {std::vector<std::string>{"summary", name}, std::vector<std::string>{"resources", "total", name}})
        if (const nlohmann::json* s = schema_of(p); s && numeric(*s)) return p;
    return {name};
}

void list_numbers(const nlohmann::json& node, const std::string& prefix, std::vector<std::string>& out, int depth) {
    const nlohmann::json& n = resolved(node);
    if (numeric(n) && !prefix.empty()) out.push_back(prefix);
    if (depth > 6) return;
    if (n.contains("properties"))
        for (const auto& [k, v] : n.at("properties").items())
            list_numbers(v, prefix.empty() ? k : prefix + "." + k, out, depth + 1);
    if (n.contains("additionalProperties") && n.at("additionalProperties").is_object())
        list_numbers(n.at("additionalProperties"), prefix + ".*", out, depth + 1);
}

}  // namespace

const nlohmann::json& report_schema() {
    static const nlohmann::json s = nlohmann::json::parse(kReportSchemaText);
    return s;
}

const std::vector<std::string>& report_figure_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> shortn, dotted;
        list_numbers(report_schema(), "", dotted, 0);
        for (const auto& d : dotted)
            for (const char* section : {"summary.", "resources.total."})
                if (d.rfind(section, 0) == 0 && d.find('.', std::string(section).size()) == std::string::npos)
                    shortn.push_back(d.substr(std::string(section).size()));
        shortn.insert(shortn.end(), dotted.begin(), dotted.end());
        return shortn;
    }();
    return names;
}

std::string report_figure_problem(const std::string& name) {
    const std::vector<std::string> path = full_path(name);
    bool empty_part = name.empty();
    for (const auto& p : split(name)) empty_part = empty_part || p.empty();
    const nlohmann::json* s = empty_part ? nullptr : schema_of(path);
    if (s && numeric(*s)) return "";
    if (s && has_type(*s, "array"))
        return "'" + name + "' is a list (one entry per frame or per block), not one figure";
    if (s) return "'" + name + "' is not a number of report.json";
    return "unknown figure '" + name + "'" + did_you_mean(name, report_figure_names()) +
           " (a number of report.json's summary or resources.total, or its dotted path in report.json)";
}

double report_figure(const nlohmann::json& report, const std::string& name) {
    const nlohmann::json* n = &report;
    for (const auto& part : full_path(name)) {
        if (!n->is_object() || !n->contains(part)) throw std::out_of_range("report.json has no figure '" + name + "'");
        n = &n->at(part);
    }
    if (!n->is_number()) throw std::out_of_range("report.json's '" + name + "' is not a number");
    return n->get<double>();
}

}  // namespace orbvp
