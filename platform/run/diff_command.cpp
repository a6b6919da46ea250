// `orbvp diff OUT_A OUT_B`: the two reports' parameters and figures compared. The figures are
// the summary's latency, throughput, energy and power, the resources' totals, each command's
// mean cycles over the good frames (as `orbvp explain` counts them), and per block its
// busy and stall cycles per frame (the report's totals over the run over summary.frames); a
// block only one design has shows on its side only.
#include "platform/run/diff_command.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "platform/host/input_error.hpp"
#include "platform/run/command_budget.hpp"
#include "platform/run/report_table.hpp"
#include "platform/run/run_folder_report.hpp"

namespace orbvp {
namespace {

const char* const kSummaryFigures[] = {
    "latency_ms",  "throughput_fps", "sustained_fps",       "energy_per_frame_mj", "energy_per_frame_camera_rate_mj",
    "avg_power_w", "peak_power_w",   "camera_rate_power_w", "features_per_frame"};
const char* const kResourceFigures[] = {"aluts", "registers", "bram_bytes", "m20k_blocks", "dsps"};
const char* const kModuleFigures[] = {"busy_cycles", "stall_cycles"};

struct Run {
    std::string outdir, path;
    nlohmann::json report;
    double frames = 1;
    std::string scenario, version;  // "" when the report does not say
    explicit Run(const std::string& dir) : outdir(dir), path(dir + "/report.json"), report(load_run_report(dir)) {
        frames = std::max(1.0, report_number(section("summary"), "frames", where("summary")));
        if (report.contains("scenario") && report["scenario"].is_string())
            scenario = report["scenario"].get<std::string>();
        if (report.contains("orbvp_version") && report["orbvp_version"].is_string())
            version = report["orbvp_version"].get<std::string>();
    }
    // "OUT/report.json: summary", as the messages name a key.
    std::string where(const std::string& key) const { return path + ": " + key; }
    const nlohmann::json& section(const std::string& key) const {
        if (!report.contains(key)) throw InputError(where(key) + ": missing");
        if (!report[key].is_object()) throw InputError(where(key) + ": expected an object");
        return report[key];
    }
};

ReportTable parameter_table() {
    return ReportTable({{"parameter", "parameter", ""},
                        {"a", "A", ""},
                        {"a_origin", "set in A", ""},
                        {"b", "B", ""},
                        {"b_origin", "set in B", ""}});
}
ReportTable figure_table() {
    return ReportTable({{"figure", "figure", ""},
                        {"a", "A", "%.7g"},
                        {"b", "B", "%.7g"},
                        {"change", "change", "%+.7g"},
                        {"change_pct", "change %", "%+.1f %%"}});
}

nlohmann::json figure(const std::string& name, const nlohmann::json& a, const nlohmann::json& b) {
    nlohmann::json row = {{"figure", name}, {"a", a}, {"b", b}, {"change", nullptr}, {"change_pct", nullptr}};
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        row["change"] = y - x;
        if (x != 0) row["change_pct"] = 100.0 * (y - x) / std::fabs(x);
    }
    return row;
}

std::string value_text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

ReportTable differing_parameters(const Run& a, const Run& b) {
    const nlohmann::json &pa = a.section("parameters"), &pb = b.section("parameters");
    const nlohmann::json &oa = a.section("parameter_origins"), &ob = b.section("parameter_origins");
    std::set<std::string> keys;
    for (const auto& [k, v] : pa.items()) keys.insert(k);
    for (const auto& [k, v] : pb.items()) keys.insert(k);
    ReportTable t = parameter_table();
    for (const std::string& k : keys) {
        const nlohmann::json va = pa.contains(k) ? pa[k] : nlohmann::json(),
                             vb = pb.contains(k) ? pb[k] : nlohmann::json();
        if (va == vb) continue;
        t.add({{"parameter", k},
               {"a", va.is_null() ? va : nlohmann::json(value_text(va))},
               {"a_origin", oa.contains(k) ? oa[k] : nlohmann::json()},
               {"b", vb.is_null() ? vb : nlohmann::json(value_text(vb))},
               {"b_origin", ob.contains(k) ? ob[k] : nlohmann::json()}});
    }
    return t;
}

ReportTable figures(const Run& a, const Run& b) {
    ReportTable t = figure_table();
    const nlohmann::json &sa = a.section("summary"), &sb = b.section("summary");
    for (const char* k : kSummaryFigures)
        t.add(figure(std::string("summary.") + k, report_number(sa, k, a.where("summary")),
                     report_number(sb, k, b.where("summary"))));
    const nlohmann::json &ra = report_field(a.section("resources"), "total", a.where("resources")),
                         &rb = report_field(b.section("resources"), "total", b.where("resources"));
    for (const char* k : kResourceFigures)
        t.add(figure(std::string("resources.total.") + k, report_number(ra, k, a.where("resources.total")),
                     report_number(rb, k, b.where("resources.total"))));
    // Each command's mean cycles over the good frames, by its name ("EXTRACT 0").
    std::map<std::string, std::pair<nlohmann::json, nlohmann::json>> commands;
    std::vector<std::string> order;
    for (const auto& [run, side] : {std::pair<const Run*, int>{&a, 0}, {&b, 1}})
        for (const CommandBudget::Command& c : CommandBudget::of(run->report, run->path).commands) {
            if (!commands.count(c.name())) order.push_back(c.name());
            (side == 0 ? commands[c.name()].first : commands[c.name()].second) = c.cycles;
        }
    for (const std::string& name : order)
        t.add(figure("commands." + name + ".cycles_per_frame", commands[name].first, commands[name].second));
    const nlohmann::json &ma = a.section("modules"), &mb = b.section("modules");
    std::set<std::string> blocks;
    for (const auto& [k, v] : ma.items()) blocks.insert(k);
    for (const auto& [k, v] : mb.items()) blocks.insert(k);
    for (const std::string& block : blocks)
        for (const char* k : kModuleFigures) {
            // cycles per frame; absent where the block has no such figure (or is not in that design)
            const auto per_frame = [&](const Run& r, const nlohmann::json& m) {
                if (!m.contains(block) || !m[block].is_object() || !m[block].contains(k)) return nlohmann::json();
                return nlohmann::json(report_number(m[block], k, r.where("modules." + block)) / r.frames);
            };
            const nlohmann::json va = per_frame(a, ma), vb = per_frame(b, mb);
            if (va.is_null() && vb.is_null()) continue;
            if (va.is_number() && vb.is_number() && va.get<double>() == 0 && vb.get<double>() == 0)
                continue;  // idle in both
            t.add(figure("modules." + block + "." + k + "_per_frame", va, vb));
        }
    return t;
}

nlohmann::json describe(const Run& r) {
    return {{"outdir", r.outdir}, {"scenario", r.scenario}, {"orbvp_version", r.version}};
}

}  // namespace

int run_diff(const DiffOptions& o) {
    try {
        const Run a(o.a), b(o.b);
        const ReportTable params = differing_parameters(a, b);
        const ReportTable figs = figures(a, b);
        if (o.json) {
            std::cout << nlohmann::json({{"a", describe(a)},
                                         {"b", describe(b)},
                                         {"parameters", params.rows()},
                                         {"figures", figs.rows()}})
                             .dump(2)
                      << "\n";
            return 0;
        }
        const auto line = [](const char* side, const Run& r) {
            return std::string(side) + ": " + r.outdir + " (" + (r.scenario.empty() ? "no scenario" : r.scenario) +
                   (r.version.empty() ? "" : ", orbvp " + r.version) + ")\n";
        };
        std::cout << "# orbvp diff\n\n" << line("A", a) << line("B", b) << "\n## Parameters that differ\n\n";
        std::cout << (params.empty() ? std::string("None: both runs used the same parameters.\n") : params.markdown());
        std::cout << "\n## Figures\n\nchange = B - A; change % relative to A; cycles per frame are the run's totals "
                     "over its frames.\n\n"
                  << figs.markdown();
        return 0;
    } catch (const InputError& e) {
        std::cerr << "orbvp diff: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const nlohmann::json::exception& e) {
        std::cerr << "orbvp diff: unexpected content in a report.json: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace orbvp
