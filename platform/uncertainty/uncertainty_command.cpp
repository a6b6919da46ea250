#include "platform/uncertainty/uncertainty_command.hpp"

#include <filesystem>
#include <thread>

#include "platform/host/input_error.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/output/output_lock.hpp"
#include "platform/sweep/sweep_backend.hpp"
#include "platform/sweep/sweep_outdir.hpp"
#include "platform/uncertainty/tornado_plot.hpp"
#include "platform/uncertainty/uncertainty_report.hpp"

namespace orbvp {
namespace fs = std::filesystem;

int run_uncertainty(const UncertaintyOptions& o) {
    try {
        if (o.samples < 2) throw InputError("-n: expected at least 2 samples, not " + std::to_string(o.samples));
        const UncertaintyPlan plan =
            plan_uncertainty(o.scenario, std::size_t(o.samples), o.seed, o.outdir);  // errors first
        if (plan.sampled.empty()) throw InputError(plan.scenario + ": no parameter has a range to sample");
        PointsOutdir kind{
            "orbvp uncertainty", "uncertainty.json", {"runs", "tech", "uncertainty.json", "uncertainty.md"}};
        for (const auto& f : tornado_figures()) kind.names.insert(tornado_file(f));
        const std::unique_ptr<OutputLock> lock = claim_points_outdir(o.outdir, kind, true);
        fs::create_directories(fs::path(o.outdir) / "tech");
        for (const auto& [file, text] : plan.technology_files) {
            AtomicFiles f({{file, rewritten_by_sweep}}, {});
            write_text_file(f.staging(0), text);
            f.commit();
        }
        const unsigned jobs = o.jobs > 0 ? unsigned(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
        LocalBackend backend(plan.scenario, o.outdir, jobs);
        ReportsByHash reports;
        std::size_t failed = 0;
        for (auto& r : backend.evaluate(plan.distinct_points())) {
            if (r.completed()) reports.emplace(r.point.hash, std::move(r.result.report));
            else ++failed;
        }
        const nlohmann::json study = uncertainty_json(plan, reports);
        for (const auto& [name, text] : {std::pair<std::string, std::string>{"uncertainty.json", study.dump(2) + "\n"},
                                         {"uncertainty.md", uncertainty_markdown(study)}}) {
            AtomicFiles f({{(fs::path(o.outdir) / name).string(), rewritten_by_sweep}}, {});
            write_text_file(f.staging(0), text);
            f.commit();
        }
        if (!reports.empty()) plot_tornados(o.outdir, study);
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
