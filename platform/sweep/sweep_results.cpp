#include "platform/sweep/sweep_results.hpp"

#include <cstdio>
#include <filesystem>

#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"

namespace orbvp {
namespace fs = std::filesystem;

std::string point_run_dir(const std::string& outdir, const SweepPoint& p) {
    return (fs::path(outdir) / "runs" / p.hash).string();
}

void read_figures(PointRecord& r) {
    if (!r.result.ok) return;
    const nlohmann::json& rep = r.result.report;
    try {
        const nlohmann::json& s = rep.at("summary");
        const nlohmann::json& t = rep.at("resources").at("total");
        for (const auto& f : sweep_figures())
            r.figures[f] = s.contains(f) ? s.at(f).get<double>() : t.at(f).get<double>();
        r.completed_frames = 0;
        for (const auto& f : rep.at("frames")) r.completed_frames += f.value("status", "ok") == "ok" ? 1 : 0;
    } catch (const nlohmann::json::exception& e) {
        r.result.ok = false;
        r.result.error = "report.json lacks a figure (" + std::string(e.what()) + ")";
        r.figures.clear();
    }
}

void mark_pareto(std::vector<PointRecord>& records, const std::vector<std::string>& objectives) {
    auto better_or_equal = [&](const PointRecord& a, const PointRecord& b, bool& strictly) {
        strictly = false;
        for (const auto& o : objectives) {
            double x = a.figures.at(o), y = b.figures.at(o);
            if (figure_is_maximized(o)) std::swap(x, y);
            if (x > y) return false;
            if (x < y) strictly = true;
        }
        return true;
    };
    for (auto& a : records) {
        a.pareto = a.completed();
        if (!a.pareto) continue;
        for (const auto& b : records) {
            bool strictly = false;
            if (&a != &b && b.completed() && better_or_equal(b, a, strictly) && strictly) {
                a.pareto = false;
                break;
            }
        }
    }
}

namespace {

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string number(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

}  // namespace

std::string results_csv(const SweepSpec& spec, const std::vector<PointRecord>& records) {
    std::string out;
    for (const auto& k : spec.varied_keys()) out += csv_field(k) + ",";
    for (const auto& f : sweep_figures()) out += f + ",";
    out += "pareto,status,run_dir\n";
    for (const auto& r : records) {
        for (const auto& [k, v] : r.point.values) out += csv_field(v) + ",";
        for (const auto& f : sweep_figures()) out += (r.result.ok ? number(r.figures.at(f)) : "") + ",";
        out += std::string(r.pareto ? "1" : "0") + "," + (r.result.ok ? "ok" : "failed") + "," + csv_field(r.run_dir) +
               "\n";
    }
    return out;
}

nlohmann::json results_json(const SweepSpec& spec, const std::vector<PointRecord>& records) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& r : records) {
        nlohmann::json params = nlohmann::json::object(), figures = nlohmann::json::object();
        for (const auto& [k, v] : r.point.values) params[k] = v;
        for (const auto& [k, v] : r.figures) figures[k] = v;
        nlohmann::json p = {{"parameters", params}, {"figures", figures},
                            {"pareto", r.pareto},   {"status", r.result.ok ? "ok" : "failed"},
                            {"run_dir", r.run_dir}, {"hash", r.point.hash},
                            {"reused", r.reused},   {"wall_s", r.result.wall_s}};
        if (!r.result.ok) {
            p["error"] = r.result.error;
            p["exit_code"] = r.result.exit_code;
        }
        points.push_back(p);
    }
    nlohmann::json fixed = nlohmann::json::object();
    for (const auto& [k, v] : spec.fixed) fixed[k] = v;
    return {{"spec", spec.path},
            {"scenario", spec.scenario},
            {"set", fixed},
            {"varied", spec.varied_keys()},
            {"objectives", spec.objectives},
            {"points", points}};
}

void write_results(const std::string& outdir, const SweepSpec& spec, const std::vector<PointRecord>& records) {
    for (const auto& [name, text] : {std::pair<std::string, std::string>{"results.csv", results_csv(spec, records)},
                                     {"results.json", results_json(spec, records).dump(2) + "\n"}}) {
        AtomicFiles f({{(fs::path(outdir) / name).string(), rewritten_by_sweep}}, {});
        write_text_file(f.staging(0), text);
        f.commit();
    }
}

}  // namespace orbvp
