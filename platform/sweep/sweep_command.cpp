// `orbvp sweep SPEC.yaml -o OUTDIR [-j N] [--backend local|slurm [--chunk K] [--no-wait]]` and
// `orbvp sweep --collect OUTDIR`: a design-space sweep (or a
// deadline question), each point one `orbvp run` process, figures from their report.json.
// OUTDIR gets runs/<hash>/ (one run folder per point), results.csv, results.json, pareto.png,
// one <parameter>.png per varied parameter and, for a find: spec, answer.json, each file written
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
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

// OUTDIR/sweep.json: which spec the folder belongs to, for `orbvp sweep --collect OUTDIR`.
std::string plan_file(const std::string& outdir) { return (fs::path(outdir) / "sweep.json").string(); }

}  // namespace

int run_sweep(SweepOptions o) {
    try {
        if (!o.collect.empty()) {
            const std::string plan = plan_file(o.collect);
            try {
                o.spec =
                    nlohmann::json::parse(read_input_file(plan, "file", kMaxReportBytes)).at("spec").get<std::string>();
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
        const SweepSpec spec = load_sweep_spec(o.spec);  // every error before anything runs
        if (spec.find && (!o.wait || !o.collect.empty()))
            throw InputError(o.spec +
                             ": a find: spec decides each round from the last: it cannot --no-wait or --collect");
        const std::vector<SweepPoint> points = spec.find ? std::vector<SweepPoint>{} : spec.points();
        // a foreign folder is refused before anything runs
        const std::unique_ptr<OutputLock> lock = claim_sweep_outdir(o.outdir, spec, o.collect.empty());
        if (o.collect.empty()) {
            AtomicFiles plan({{plan_file(o.outdir), rewritten_by_sweep}}, {});
            write_text_file(plan.staging(0),
                            nlohmann::json{{"spec", fs::absolute(o.spec).string()}, {"backend", o.backend}}.dump(2) +
                                "\n");
            plan.commit();
        }
        const unsigned jobs = o.jobs > 0 ? unsigned(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
        const std::vector<std::string> run_args =
            point_run_args(spec.outputs, (fs::path(o.outdir) / "frame-cache").string());
        LocalBackend local(spec.scenario, o.outdir, jobs, run_args);
        SlurmBackend slurm(spec.scenario, o.outdir, o.chunk, o.wait, run_args, spec.slurm.overridden_by(given));
        SweepBackend& backend = o.backend == "slurm" ? static_cast<SweepBackend&>(slurm) : local;
        local.figures = slurm.figures = spec.figures();
        if (!o.collect.empty()) {
            std::vector<PointRecord> records = collect_points(o.outdir, points, spec.figures());
            mark_pareto(records, spec.objectives);
            write_results(o.outdir, spec, records);
            std::size_t failed = 0;
            for (const auto& r : records) failed += r.completed() ? 0 : 1;
            plot_sweep(o.outdir, spec, records);
            std::printf("sweep: collected %zu points, %zu failed or not done -> %s/results.csv\n", records.size(),
                        failed, o.outdir.c_str());
            return failed > 0 ? 1 : 0;
        }
        if (o.backend == "slurm" && !o.wait) {
            slurm.evaluate(points);
            std::printf("sweep: Slurm job %s submitted; when it is done: orbvp sweep --collect %s\n",
                        slurm.job_id().c_str(), o.outdir.c_str());
            return 0;
        }

        std::vector<PointRecord> records;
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
        return (spec.find ? run_failed : failed) > 0 ? 1 : code;
    } catch (...) {
        return command_failed("orbvp sweep");
    }
}

}  // namespace orbvp
