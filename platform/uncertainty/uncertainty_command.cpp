#include "platform/uncertainty/uncertainty_command.hpp"

#include <filesystem>
#include <optional>
#include <thread>

#include "platform/host/input_error.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/output/output_lock.hpp"
#include "platform/run/point_runner.hpp"
#include "platform/sweep/slurm_backend.hpp"
#include "platform/sweep/sweep_backend.hpp"
#include "platform/sweep/sweep_outdir.hpp"
#include "platform/uncertainty/histogram_plot.hpp"
#include "platform/uncertainty/tornado_plot.hpp"
#include "platform/uncertainty/uncertainty_report.hpp"
#include "tlm/config/input_file.hpp"
#include "tlm/yaml_checks.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

// The names a study writes at the top of its OUTDIR.
PointsOutdir study_outdir() {
    PointsOutdir kind{"orbvp uncertainty",
                      "uncertainty.json",
                      {"runs", "tech", "slurm", "frame-cache", "scenario.yaml", "uncertainty.json", "uncertainty.md",
                       against_folder()}};
    for (const auto& f : tornado_figures()) kind.names.insert(tornado_file(f));
    for (const auto& f : histogram_figures()) kind.names.insert(histogram_file(f));
    return kind;
}

struct StudyRuns {
    ReportsByHash reports;
    std::size_t failed = 0;
};

// Runs the plan's points not yet done under outdir (claimed by the caller).
StudyRuns run_study(const UncertaintyPlan& plan, const std::string& outdir, const UncertaintyOptions& o) {
    fs::create_directories(fs::path(outdir) / "tech");
    write_technology_files(plan);
    const unsigned jobs = o.jobs > 0 ? unsigned(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
    const std::vector<std::string> run_args =
        point_run_args(OutputSet::report_only(), (fs::path(outdir) / "frame-cache").string());
    LocalBackend local(plan.scenario, outdir, jobs, run_args);
    SlurmBackend slurm(plan.scenario, outdir, o.chunk, true, run_args);
    SweepBackend& backend = o.backend == "slurm" ? static_cast<SweepBackend&>(slurm) : local;
    const std::vector<PointRecord> records = backend.evaluate(plan.distinct_points());
    StudyRuns runs;
    for (const auto& r : records) runs.failed += r.completed() ? 0 : 1;
    add_reports(records, runs.reports);
    return runs;
}

// uncertainty.json, uncertainty.md, the plots and scenario.yaml: the text of the scenario the
// study sampled, by which `orbvp run` of the same scenario finds it (platform/run/uncertainty_sibling).
void write_study(const std::string& outdir, const UncertaintyPlan& plan, const nlohmann::json& study,
                 const std::map<std::string, std::vector<double>>& samples) {
    write_study_tables(outdir, study,
                       {{"scenario.yaml", read_input_file(plan.scenario, "scenario file", kMaxYamlBytes)}});
    if (samples.empty()) return;
    plot_tornados(outdir, study);
    plot_histograms(outdir, study, samples);
}

}  // namespace

int run_uncertainty(const UncertaintyOptions& o) {
    try {
        if (o.backend != "local" && o.backend != "slurm")
            throw InputError("--backend: expected local or slurm, not '" + o.backend + "'");
        if (o.samples < 2) throw InputError("-n: expected at least 2 samples, not " + std::to_string(o.samples));
        const std::string other_dir = (fs::path(o.outdir) / against_folder()).string();
        const UncertaintyPlan plan =
            plan_uncertainty(o.scenario, std::size_t(o.samples), o.seed, o.outdir, o.sets);  // errors first
        if (plan.sampled.empty()) throw InputError(plan.scenario + ": no parameter has a range to sample");
        std::optional<UncertaintyPlan> other;
        if (!o.against.empty()) other = plan_uncertainty(o.against, std::size_t(o.samples), o.seed, other_dir, o.sets);
        const std::unique_ptr<OutputLock> lock = claim_points_outdir(o.outdir, study_outdir(), true);
        const std::unique_ptr<OutputLock> other_lock =
            other ? claim_points_outdir(other_dir, study_outdir(), true) : nullptr;
        const StudyRuns runs = run_study(plan, o.outdir, o);
        nlohmann::json study = uncertainty_json(plan, runs.reports);
        std::size_t failed = runs.failed;
        if (other) {
            const StudyRuns other_runs = run_study(*other, other_dir, o);
            failed += other_runs.failed;
            write_study(other_dir, *other, uncertainty_json(*other, other_runs.reports),
                        figure_samples(*other, other_runs.reports));
            study["against"] = comparison_json(plan, runs.reports, *other, other_runs.reports);
        }
        write_study(o.outdir, plan, study, figure_samples(plan, runs.reports));
        const nlohmann::json& lat = study.at("figures").at("latency_ms");
        if (lat.contains("p5"))
            Verbosity::say(0,
                           "uncertainty: %zu samples, %zu runs failed; latency_ms %.4g [%.4g, %.4g] (5-95 %%) -> "
                           "%s/uncertainty.md\n",
                           plan.samples.size(), failed, lat["p50"].get<double>(), lat["p5"].get<double>(),
                           lat["p95"].get<double>(), o.outdir.c_str());
        return failed > 0 ? 1 : 0;
    } catch (...) {
        return command_failed("orbvp uncertainty");
    }
}

}  // namespace orbvp
