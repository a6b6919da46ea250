#include "platform/sweep/sweep_results.hpp"

#include <cstdio>
#include <filesystem>

#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/report/report_figures.hpp"

namespace orbvp {
namespace fs = std::filesystem;

std::string point_run_dir(const std::string& outdir, const SweepPoint& p) {
    return (fs::path(outdir) / "runs" / p.hash).string();
}

namespace {

// "84 timeout" for the frames of a run that completed none, and the camera's skipped frames.
std::string no_frame_reason(const nlohmann::json& rep) {
    std::map<std::string, int> by_status;
    for (const auto& f : rep.at("frames")) ++by_status[f.value("status", "ok")];
    std::string counts;
    for (const auto& [status, n] : by_status) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + status;
    const double skipped = rep.at("summary").value("skipped_frames", 0.0);
    if (skipped > 0)
        counts +=
            (counts.empty() ? "" : ", ") + std::to_string(static_cast<long long>(skipped)) + " skipped by the camera";
    return "no frame completed (" + (counts.empty() ? std::string("the run reported none") : counts) +
           "): no per-frame figures";
}

}  // namespace

void read_figures(PointRecord& r, const std::vector<std::string>& names) {
    if (!r.result.ok) return;
    const nlohmann::json& rep = r.result.report;
    r.figures.clear();
    r.no_frame.clear();
    try {
        r.completed_frames = 0;
        for (const auto& f : rep.at("frames")) r.completed_frames += f.value("status", "ok") == "ok" ? 1 : 0;
        if (r.completed_frames == 0) {
            r.no_frame = no_frame_reason(rep);
            return;
        }
        for (const auto& f : names) r.figures[f] = report_figure(rep, f);
    } catch (const std::exception& e) {  // nlohmann's and report_figure's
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
    const std::vector<std::string> figures = spec.figures();
    for (const auto& f : figures) out += csv_field(f) + ",";
    out += "pareto,status,run_dir";
    // the intervals after every column of a sweep without them, which keep their places
    const bool intervals = spec.uncertainty.on();
    if (intervals)
        for (const auto& f : figures)
            out += "," + csv_field(f + "_p5") + "," + csv_field(f + "_p50") + "," + csv_field(f + "_p95");
    out += "\n";
    for (const auto& r : records) {
        for (const auto& [k, v] : r.point.values) out += csv_field(v) + ",";
        for (const auto& f : figures) out += (r.completed() ? number(r.figures.at(f)) : "") + ",";
        out += std::string(r.pareto ? "1" : "0") + "," + r.status() + "," + csv_field(r.run_dir);
        if (intervals)
            for (const auto& f : figures) {
                const auto it = r.intervals.find(f);
                out += it == r.intervals.end()
                           ? std::string(",,,")
                           : "," + number(it->second.p5) + "," + number(it->second.p50) + "," + number(it->second.p95);
            }
        out += "\n";
    }
    return out;
}

nlohmann::json results_json(const SweepSpec& spec, const std::vector<PointRecord>& records) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& r : records) {
        nlohmann::json params = nlohmann::json::object(), figures = nlohmann::json::object();
        for (const auto& [k, v] : r.point.values) params[k] = v;
        for (const auto& [k, v] : r.figures) figures[k] = v;
        nlohmann::json p = {{"parameters", params}, {"figures", figures},       {"pareto", r.pareto},
                            {"status", r.status()}, {"run_dir", r.run_dir},     {"hash", r.point.hash},
                            {"reused", r.reused},   {"wall_s", r.result.wall_s}};
        if (!r.completed()) p["error"] = r.error();
        if (!r.result.ok) p["exit_code"] = r.result.exit_code;
        if (spec.uncertainty.on()) {
            nlohmann::json intervals = nlohmann::json::object();
            for (const auto& [k, v] : r.intervals) intervals[k] = {{"p5", v.p5}, {"p50", v.p50}, {"p95", v.p95}};
            p["intervals"] = intervals;
            p["uncertainty_dir"] = r.study_dir;
        }
        points.push_back(p);
    }
    nlohmann::json fixed = nlohmann::json::object();
    for (const auto& [k, v] : spec.fixed) fixed[k] = v;
    nlohmann::json j = {{"spec", spec.path},
                        {"scenario", spec.scenario},
                        {"set", fixed},
                        {"varied", spec.varied_keys()},
                        {"objectives", spec.objectives},
                        {"points", points}};
    if (spec.uncertainty.on())
        j["uncertainty"] = {{"samples", spec.uncertainty.samples}, {"seed", spec.uncertainty.seed}};
    return j;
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
