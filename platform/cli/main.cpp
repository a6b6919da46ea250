// orbvp: the virtual platform's command-line program.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <systemc>

#include "platform/calibrate/calibrate_command.hpp"
#include "platform/cli/commands.hpp"
#include "platform/cli/completion.hpp"
#include "platform/host/input_error.hpp"
#include "platform/host/version.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/run/diff_command.hpp"
#include "platform/run/explain_command.hpp"
#include "platform/run/run_command.hpp"
#include "platform/sweep/sweep_command.hpp"
#include "platform/uncertainty/sweep_point_studies.hpp"
#include "platform/uncertainty/uncertainty_command.hpp"
#include "tlm/config/closest_names.hpp"
#include "tlm/config/param_set.hpp"

// The commands and their options as the command line declares them, for `orbvp completion`.
static std::vector<orbvp::CompletionCommand> completion_table(const std::vector<CLI::App*>& commands) {
    std::vector<orbvp::CompletionCommand> table;
    for (const CLI::App* c : commands) {
        if (c->get_group().empty()) continue;  // sweep-task: the Slurm job script's, not a person's
        orbvp::CompletionCommand command{c->get_name(), c->get_description(), {}};
        for (const CLI::Option* o : c->get_options()) {
            orbvp::CompletionOption option;
            for (const auto& s : o->get_snames()) option.names.push_back("-" + s);
            for (const auto& l : o->get_lnames()) option.names.push_back("--" + l);
            if (option.names.empty() || o == c->get_help_ptr()) continue;  // a positional; --help is added
            option.takes_value = o->get_type_size() != 0;
            // An IsMember check describes itself as {a,b}.
            const std::string type = o->get_type_name();
            const std::size_t open = type.find('{'), close = type.find('}', open);
            for (std::size_t at = open + 1; open != std::string::npos && close != std::string::npos && at < close;) {
                const std::size_t end = std::min(type.find(',', at), close);
                option.choices.push_back(type.substr(at, end - at));
                at = end + 1;
            }
            command.options.push_back(option);
        }
        table.push_back(command);
    }
    return table;
}

// SystemC's library provides main() and calls sc_main with the arguments.
int sc_main(int argc, char** argv) {
    CLI::App app{"orbvp - virtual platform of the FPGA ORB feature extractor (Fang et al. 2017)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("orbvp ") + orbvp::orbvp_version(), "print the version and exit");

    // An empty -o would otherwise read as "not given" (run's default out/NAME)
    const auto not_empty = [](const std::string& s) {
        return s.empty() ? std::string("an empty path: give a folder, e.g. -o out/run1") : std::string();
    };

    orbvp::ExtractOptions ex;
    auto* extract = app.add_subcommand("extract", "run the bit-accurate reference model on one image, write its CSV");
    extract->add_option("IMAGE", ex.image, "input image (PNG, JPEG or binary PGM; colour is converted to gray)")
        ->required();
    extract->add_option("-o,--output", ex.output, "feature CSV to write (parameters go to OUT.json beside it)")
        ->required()
        ->check(not_empty);
    extract->add_option("--set", ex.sets, "override a parameter: key=value (repeatable)");

    orbvp::RunOptions run;
    auto* runcmd = app.add_subcommand("run", "simulate the platform on a scenario's frames");
    runcmd->add_option("SCENARIO", run.scenario, "scenario file (YAML), e.g. scenarios/default.yaml")->required();
    runcmd->add_option("-o,--output", run.outdir, "output folder (default out/<scenario name>)")->check(not_empty);
    runcmd->add_option("--params", run.params,
                       "parameter file (parameters: {key: value}), e.g. a calibrated.yaml; "
                       "repeatable, applied after the scenario and before --set");
    runcmd->add_option("--set", run.sets, "override a parameter: key=value (repeatable)");
    runcmd->add_option("--outputs", run.outputs,
                       "what to write besides report.json and trace.csv: features, traces (trace.json, "
                       "trace.vcd, power.csv), plots (timeline.png, power.png), all (default) or report alone; "
                       "a comma list");
    runcmd
        ->add_option("--frame-cache", run.frame_cache,
                     "keep the decoded frames in this folder and read them back from it on later runs "
                     "(orbvp sweep, uncertainty and calibrate give their points OUTDIR/frame-cache)")
        ->check(not_empty);

    orbvp::WordlengthOptions wl;
    auto* wordlength = app.add_subcommand("wordlength", "orientation word-length study (paper Fig. 5): CSV + PNG");
    wordlength->add_option("INPUTS", wl.inputs, "images or folders of images")->required();
    wordlength->add_option("-o,--output", wl.outdir, "output folder")->required()->check(not_empty);
    wordlength->add_option("--set", wl.sets, "override a parameter: key=value (repeatable)");

    orbvp::SweepOptions sw;
    orbvp::CalibrateOptions cal;
    auto* calibrate =
        app.add_subcommand("calibrate", "fit parameters to measured figures: calibration.json, calibrated.yaml");
    calibrate->add_option("SPEC", cal.spec, "calibration spec (YAML): scenario, fit, measurements")->required();
    calibrate->add_option("-o,--output", cal.outdir, "output folder (calibration.json, calibrated.yaml)")
        ->required()
        ->check(not_empty);
    calibrate->add_option("-j,--jobs", cal.jobs, "runs at once (default: the machine's cores)")
        ->check(CLI::Range(1, 1024));
    auto* sweep = app.add_subcommand("sweep", "run a design-space sweep or a deadline question: results.csv, plots");
    sweep->add_option("SPEC", sw.spec, "sweep spec (YAML): scenario, set, grid, random, objectives or find");
    sweep->add_option("-o,--output", sw.outdir, "output folder (runs/, results.csv, results.json, plots)")
        ->check(not_empty);
    sweep->add_option("-j,--jobs", sw.jobs, "points run at once (default: the machine's cores)")
        ->check(CLI::Range(1, 1024));
    sweep->add_option("--backend", sw.backend, "local (this machine) or slurm (one sbatch job array)")
        ->check(CLI::IsMember({"local", "slurm"}));
    sweep->add_option("--chunk", sw.chunk, "slurm: points per array task (default 1)")->check(CLI::Range(1, 1000000));
    sweep->add_flag("!--no-wait", sw.wait, "slurm: submit and return; gather later with --collect OUTDIR");
    sweep->add_option("--collect", sw.collect, "gather the results of a submitted sweep in OUTDIR");
    sweep->add_option("--partition", sw.slurm.partition, "slurm: the partition (over the spec's slurm.partition)");
    sweep->add_option("--account", sw.slurm.account, "slurm: the account to charge (over slurm.account)");
    sweep->add_option("--time", sw.slurm.time,
                      "slurm: each array task's time limit, as sbatch --time (over slurm.time)");
    sweep
        ->add_option("--cpus-per-task", sw.slurm.cpus_per_task,
                     "slurm: CPUs per array task, each running a point (over slurm.cpus_per_task)")
        ->check(CLI::Range(1, 1024));
    sweep
        ->add_option("--sbatch-arg", sw.slurm.sbatch_args,
                     "slurm: one more sbatch option, as --sbatch-arg=--qos=low (repeatable; after slurm.sbatch_args)")
        ->allow_extra_args(false);
    sweep
        ->add_option("--uncertainty", sw.uncertainty,
                     "an uncertainty study of N samples at each point (its values fixed): 5/50/95 % columns, "
                     "error bars")
        ->check(CLI::Range(orbvp::kMinUncertaintySamples, 100000));
    std::uint64_t sweep_seed = 1;
    auto* sweep_seed_option = sweep->add_option("--uncertainty-seed", sweep_seed,
                                                "seed of every point's samples (default 1): the same seed, the same "
                                                "files");
    std::string task_script, task_batch;
    auto* sweep_task = app.add_subcommand("sweep-task", "")->group("");  // the Slurm job script's interpreter
    sweep_task->add_option("SCRIPT", task_script)->required();
    sweep_task->add_option("BATCH", task_batch)->required();
    orbvp::UncertaintyOptions unc;
    auto* uncertainty =
        app.add_subcommand("uncertainty", "intervals of every figure the assumptions' ranges imply, and their drivers");
    uncertainty->add_option("SCENARIO", unc.scenario, "scenario file (YAML); its ranged parameters are sampled")
        ->required();
    uncertainty
        ->add_option("-o,--output", unc.outdir,
                     "output folder (runs/, uncertainty.json, uncertainty.md, tornado_*.png)")
        ->required()
        ->check(not_empty);
    uncertainty->add_option("-n,--samples", unc.samples, "Latin hypercube samples (default 64)")
        ->check(CLI::Range(2, 100000));
    uncertainty->add_option("-j,--jobs", unc.jobs, "runs at once (default: the machine's cores)")
        ->check(CLI::Range(1, 1024));
    uncertainty->add_option("--seed", unc.seed, "seed of the samples (default 1): the same seed, the same files");
    uncertainty->add_option("--backend", unc.backend, "local (this machine) or slurm (one sbatch job array)")
        ->check(CLI::IsMember({"local", "slurm"}));
    uncertainty->add_option("--chunk", unc.chunk, "slurm: runs per array task (default 1)")
        ->check(CLI::Range(1, 1000000));
    uncertainty->add_option("--set", unc.sets, "fix a parameter: key=value (repeatable; a measured or fitted value)");
    uncertainty->add_option("--against", unc.against,
                            "a second scenario (e.g. a CPU baseline) studied with the same draws: P(this < it) per "
                            "figure");
    orbvp::ExplainOptions explain_opts;
    auto* explain = app.add_subcommand("explain", "the latency budget of a run: cycles per command, what bound it");
    explain->add_option("OUTDIR", explain_opts.outdir, "output folder of `orbvp run`")->required();
    explain->add_flag("--json", explain_opts.json, "the same tables as JSON");
    orbvp::DiffOptions diff_opts;
    auto* diff =
        app.add_subcommand("diff", "compare two runs: the parameters that differ, the figures with their change");
    diff->add_option("OUT_A", diff_opts.a, "output folder of `orbvp run` (the reference)")->required();
    diff->add_option("OUT_B", diff_opts.b, "output folder of `orbvp run` (the alternative)")->required();
    diff->add_flag("--json", diff_opts.json, "JSON instead of Markdown");

    std::string completion_shell;
    auto* completion = app.add_subcommand("completion", "print a shell completion script: orbvp completion bash|zsh");
    completion->add_option("SHELL", completion_shell, "bash or zsh")->required()->check(CLI::IsMember({"bash", "zsh"}));

    auto* params = app.add_subcommand("params", "print every parameter: key, default, range, reasoning (Markdown)");
    auto* regmap = app.add_subcommand("regmap", "print the accelerator's register map (Markdown)");
    bool c_header = false;
    regmap->add_flag("--c-header", c_header, "a C header for firmware instead: registers, bits, windows (docs/iss.md)");

    int verbose = 0;
    bool quiet = false;
    const std::vector<CLI::App*> commands = app.get_subcommands([](CLI::App*) { return true; });
    for (CLI::App* command : commands) {
        CLI::Option* v =
            command->add_flag("-v,--verbose", verbose, "say more: what was checked, SystemC's reports (-vv: debug)");
        command->add_flag("-q,--quiet", quiet, "errors only: no summary line, no SystemC warnings")->excludes(v);
    }

    // CLI11 would say "A subcommand is required" of a misspelt one.
    if (argc > 1 && argv[1][0] != '-' &&
        std::none_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->check_name(argv[1]); })) {
        std::string known;
        std::vector<std::string> names;
        for (const CLI::App* c : commands)
            if (!c->get_group().empty()) {
                known += (known.empty() ? "" : ", ") + c->get_name();
                names.push_back(c->get_name());
            }
        std::cerr << "orbvp: unknown command '" << orbvp::printable(argv[1]) << "'"
                  << orbvp::did_you_mean(argv[1], names) << " (expected one of: " << known << ")\n";
        return orbvp::kExitBadInput;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return orbvp::kExitBadInput;
    }
    orbvp::Verbosity::set(quiet ? -1 : verbose);
    if (*runcmd) return orbvp::run_platform(run);
    if (*sweep) {
        if (sweep_seed_option->count() > 0) sw.uncertainty_seed = sweep_seed;
        orbvp::SweepPointStudies studies;
        return orbvp::run_sweep(sw, &studies);
    }
    if (*sweep_task) return orbvp::run_sweep_task(task_batch);
    if (*calibrate) return orbvp::run_calibrate(cal);
    if (*uncertainty) return orbvp::run_uncertainty(unc);
    if (*explain) return orbvp::run_explain(explain_opts);
    if (*diff) return orbvp::run_diff(diff_opts);
    if (*completion) return orbvp::print_completion(completion_shell, completion_table(commands));
    if (*params) return orbvp::print_params();
    if (*regmap) return c_header ? orbvp::print_c_header() : orbvp::print_regmap();
    if (*extract) return orbvp::run_extract(ex);
    if (*wordlength) return orbvp::run_wordlength(wl);
    return orbvp::kExitBadInput;
}
