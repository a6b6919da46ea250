// `orbvp sweep SPEC.yaml -o OUTDIR [-j N] [--backend local|slurm [--chunk K] [--no-wait]]
// [--uncertainty N [--uncertainty-seed S]]` and
// `orbvp sweep --collect OUTDIR`: a design-space sweep (or a
// deadline question), each point one `orbvp run` process, figures from their report.json.
// OUTDIR gets runs/<hash>/ (one run folder per point), results.csv, results.json, pareto.png,
// one <parameter>.png per varied parameter, for a find: spec answer.json and, with --uncertainty N,
// each point's study (PointStudies: uncertainty/<hash>/, its runs under runs/), each file written
// under a temporary name and renamed into place. Nothing is ever deleted there: a re-run reuses
// the points already done, and a folder orbvp did not write is refused (sweep_outdir.hpp).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "platform/host/input_error.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/output/output_lock.hpp"
#include "platform/run/point_runner.hpp"
#include "platform/sweep/slurm_backend.hpp"
#include "platform/sweep/sweep_backend.hpp"
#include "platform/sweep/sweep_command.hpp"
#include "platform/sweep/sweep_find.hpp"
#include "platform/sweep/sweep_outdir.hpp"
#include "platform/sweep/sweep_plots.hpp"
#include "platform/sweep/spec_values.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

// OUTDIR/sweep.json: which spec the folder belongs to, for `orbvp sweep --collect OUTDIR`.
std::string plan_file(const std::string& outdir) { return (fs::path(outdir) / "sweep.json").string(); }

// The points' uncertainty studies asked for: the spec's `uncertainty:`, under --uncertainty and
// --uncertainty-seed, or for --collect what the submitted sweep recorded in sweep.json.
void apply_uncertainty(const SweepOptions& o, const nlohmann::json& submitted, SweepSpec& spec) {
    if (o.uncertainty != 0 && o.uncertainty < kMinUncertaintySamples)
        throw InputError("--uncertainty: expected at least " + std::to_string(kMinUncertaintySamples) +
                         " samples, not " + std::to_string(o.uncertainty));
    if (submitted.contains("uncertainty")) {
        spec.uncertainty.samples = submitted.at("uncertainty").at("samples").get<int>();
        spec.uncertainty.seed = submitted.at("uncertainty").at("seed").get<std::uint64_t>();
    }
    if (o.uncertainty > 0) spec.uncertainty.samples = o.uncertainty;
    if (o.uncertainty_seed && !spec.uncertainty.on())
        throw InputError("--uncertainty-seed: needs --uncertainty N (or the spec's uncertainty: {samples: N})");
    if (o.uncertainty_seed) spec.uncertainty.seed = *o.uncertainty_seed;
    if (spec.find && spec.uncertainty.on())
        throw InputError(o.spec +
                         ": --uncertainty: a find: spec bisects on each point's figures, not on intervals; study "
                         "its answer with orbvp uncertainty --set instead");
}

}  // namespace

int run_sweep(SweepOptions o, PointStudies* studies) {
    try {
        nlohmann::json submitted;  // --collect: the submitted sweep's sweep.json
        if (!o.collect.empty() && (o.uncertainty != 0 || o.uncertainty_seed))
            throw InputError("--uncertainty: given to the sweep that was submitted, not to --collect");
        if (!o.collect.empty()) {
            const std::string plan = plan_file(o.collect);
            try {
                submitted = nlohmann::json::parse(read_input_file(plan, "file", kMaxReportBytes));
                o.spec = submitted.at("spec").get<std::string>();
            } catch (const FileError& e) {
                throw InputError(o.collect + ": not a sweep folder (sweep.json: " + e.problem + ")");
            } catch (const nlohmann::json::exception& e) {
                throw InputError(plan + ": not a sweep plan (" + e.what() + ")");
            }
            o.outdir = o.collect;
        }
        if (o.spec.empty() || o.outdir.empty()) throw InputError("expected SPEC and -o OUTDIR, or --collect OUTDIR");
        if (o.backend != "local" && o.backend != "slurm")
            throw InputError("--backend: expected local or slurm, not '" + o.backend + "'");
        const SlurmOptions given = o.slurm;
        if (o.backend != "slurm" && !given.empty())
            throw InputError("--partition, --account, --time, --cpus-per-task and --sbatch-arg need --backend slurm");
        if (const std::string why = given.problem(); !why.empty()) throw InputError("--" + why);
        SweepSpec spec = load_sweep_spec(o.spec);  // every error before anything runs
        try {
            apply_uncertainty(o, submitted, spec);
        } catch (const nlohmann::json::exception& e) {
            throw InputError(plan_file(o.outdir) + ": not a sweep plan (" + e.what() + ")");
        }
        if (spec.find && (!o.wait || !o.collect.empty()))
            throw InputError(o.spec +
                             ": a find: spec decides each round from the last: it cannot --no-wait or --collect");
        const std::vector<SweepPoint> points = spec.find ? std::vector<SweepPoint>{} : spec.points();
        const bool studied = spec.uncertainty.on();
        std::vector<std::string> study_names;
        if (studied) {
            if (!studies) throw std::logic_error("orbvp sweep: --uncertainty without the studies to run");
            const double runs = double(points.size()) * double(spec.uncertainty.samples + 1);
            if (runs > double(kMaxSweepPoints))
                throw InputError(o.spec + ": " + std::to_string(points.size()) + " points x (" +
                                 std::to_string(spec.uncertainty.samples) + " samples + 1) = " + format_number(runs) +
                                 " runs; a sweep runs at most " + std::to_string(kMaxSweepPoints));
            studies->plan(spec, points, o.outdir);  // each point's study checked before anything runs
            study_names = studies->outdir_names();
        }
        // a foreign folder is refused before anything runs
        const std::unique_ptr<OutputLock> lock = claim_sweep_outdir(o.outdir, spec, o.collect.empty(), study_names);
        if (o.collect.empty()) {
            nlohmann::json plan{{"spec", fs::absolute(o.spec).string()}, {"backend", o.backend}};
            if (studied) plan["uncertainty"] = {{"samples", spec.uncertainty.samples}, {"seed", spec.uncertainty.seed}};
            AtomicFiles f({{plan_file(o.outdir), rewritten_by_sweep}}, {});
            write_text_file(f.staging(0), plan.dump(2) + "\n");
            f.commit();
            if (studied) studies->write_inputs();
        }
        const unsigned jobs = o.jobs > 0 ? unsigned(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
        const std::string frame_cache = (fs::path(o.outdir) / "frame-cache").string();
        const std::vector<std::string> run_args = point_run_args(spec.outputs, frame_cache);
        LocalBackend local(spec.scenario, o.outdir, jobs, run_args);
        SlurmBackend slurm(spec.scenario, o.outdir, o.chunk, o.wait, run_args, spec.slurm.overridden_by(given));
        SweepBackend& backend = o.backend == "slurm" ? static_cast<SweepBackend&>(slurm) : local;
        local.figures = slurm.figures = spec.figures();
        // The studies' runs write their report only, whatever the points write (as orbvp uncertainty's).
        const std::vector<std::string> study_args = point_run_args(OutputSet::report_only(), frame_cache);
        LocalBackend study_local(spec.scenario, o.outdir, jobs, study_args);
        SlurmBackend study_slurm(spec.scenario, o.outdir, o.chunk, o.wait, study_args, spec.slurm.overridden_by(given));
        study_slurm.batch_name = "uncertainty";
        SweepBackend& study_backend = o.backend == "slurm" ? static_cast<SweepBackend&>(study_slurm) : study_local;
        study_local.figures = study_slurm.figures = spec.figures();
        const std::vector<SweepPoint> study_runs = studied ? studies->runs() : std::vector<SweepPoint>{};

        std::vector<PointRecord> records;
        std::size_t study_failed = 0;
        // Each point's study from its runs' records, before results.csv is written.
        const auto finish_studies = [&](const std::vector<PointRecord>& runs) {
            if (!studied) return;
            for (const auto& r : runs) study_failed += r.completed() ? 0 : 1;
            studies->finish(runs, records);
            Verbosity::say(0, "sweep: uncertainty of %zu points, %zu samples each: %zu runs failed -> %s/%s/\n",
                           records.size(), std::size_t(spec.uncertainty.samples), study_failed, o.outdir.c_str(),
                           study_names.front().c_str());
        };
        if (!o.collect.empty()) {
            records = collect_points(o.outdir, points, spec.figures());
            finish_studies(collect_points(o.outdir, study_runs, spec.figures()));
            mark_pareto(records, spec.objectives);
            write_results(o.outdir, spec, records);
            std::size_t failed = 0;
            for (const auto& r : records) failed += r.completed() ? 0 : 1;
            plot_sweep(o.outdir, spec, records);
            std::printf("sweep: collected %zu points, %zu failed or not done -> %s/results.csv\n", records.size(),
                        failed, o.outdir.c_str());
            return failed + study_failed > 0 ? 1 : 0;
        }
        if (o.backend == "slurm" && !o.wait) {
            slurm.evaluate(points);
            if (studied) study_slurm.evaluate(study_runs);
            const std::string ids =
                slurm.job_id() + (study_slurm.job_id().empty() ? "" : " and " + study_slurm.job_id());
            std::printf("sweep: Slurm job %s submitted; when it is done: orbvp sweep --collect %s\n", ids.c_str(),
                        o.outdir.c_str());
            return 0;
        }

        int code = 0;
        if (spec.find) {
            FindOutcome f = run_find(spec, backend, jobs);
            records = std::move(f.records);
            AtomicFiles a({{(fs::path(o.outdir) / "answer.json").string(), rewritten_by_sweep}}, {});
            write_text_file(a.staging(0), f.answer.dump(2) + "\n");
            a.commit();
            if (f.answered)
                Verbosity::say(0,
                               "sweep: %s = %s is the smallest value that meets \"%s\" (%zu runs) -> %s/answer.json\n",
                               spec.find->parameter.c_str(), f.answer["value"].dump().c_str(),
                               spec.find->require.text().c_str(), records.size(), o.outdir.c_str());
            else std::fprintf(stderr, "orbvp sweep: no answer: %s\n", f.answer["reason"].get<std::string>().c_str());
            code = f.answered ? 0 : 1;
        } else {
            records = backend.evaluate(points);
            finish_studies(study_backend.evaluate(study_runs));
        }
        mark_pareto(records, spec.objectives);
        write_results(o.outdir, spec, records);
        // A find: meets points that complete no frame below its answer; a grid point that does is a
        // failure to report.
        std::size_t failed = 0, run_failed = 0;
        for (const auto& r : records) {
            failed += r.completed() ? 0 : 1;
            run_failed += r.result.ok ? 0 : 1;
        }
        plot_sweep(o.outdir, spec, records);
        Verbosity::say(0, "sweep: %zu points, %zu failed -> %s/results.csv\n", records.size(), failed,
                       o.outdir.c_str());
        return (spec.find ? run_failed : failed + study_failed) > 0 ? 1 : code;
    } catch (...) {
        return command_failed("orbvp sweep");
    }
}

}  // namespace orbvp
