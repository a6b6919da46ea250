// The sweep's pieces without running the platform: the `require` language, spec errors, the
// points a spec names (grid order, reproducible random draws), the Pareto front, and the
// bisection of a deadline question on a backend whose figures are known.
#define BOOST_TEST_MODULE test_sweep
#include "tlm/testing/sc_test_main.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "platform/report/report_figures.hpp"
#include "platform/sweep/sweep_find.hpp"
#include "platform/sweep/sweep_results.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace orbvp;

namespace {

const test::ScratchDir& tmp() {
    static const test::ScratchDir t("sweep_unit");
    return t;
}

std::string scenario() { return fs::absolute("scenarios/default.yaml").string(); }

std::string write_spec(const std::string& name, const std::string& body) {
    const std::string p = tmp() / name;
    std::ofstream(p) << "scenario: " << scenario() << "\n" << body;
    return p;
}

std::map<std::string, double> figures(double latency, double skipped) {
    std::map<std::string, double> f;
    for (const auto& k : sweep_figures()) f[k] = 1;
    f["latency_ms"] = latency;
    f["skipped_frames"] = skipped;
    return f;
}

const RequireExpr::FigureCheck kFigures = report_figure_problem;

// Figures as a known function of the parameter, so the bisection's answer is known exactly.
struct FunctionBackend : SweepBackend {
    std::function<std::map<std::string, double>(double)> f;
    std::function<int(double)> completed = [](double) { return 1; };  // frames with status ok
    int calls = 0;
    std::vector<PointRecord> evaluate(const std::vector<SweepPoint>& pts) override {
        std::vector<PointRecord> out;
        for (const auto& p : pts) {
            ++calls;
            PointRecord r;
            r.point = p;
            r.result.ok = true;
            r.figures = f(std::stod(p.values[0].second));
            r.completed_frames = completed(std::stod(p.values[0].second));
            out.push_back(r);
        }
        return out;
    }
};

}  // namespace

BOOST_AUTO_TEST_CASE(require_language) {
    RequireExpr e("skipped_frames == 0 and latency_ms <= 16.7", kFigures);
    BOOST_TEST(e.holds(figures(16.7, 0)));
    BOOST_TEST(!e.holds(figures(16.8, 0)));
    BOOST_TEST(!e.holds(figures(1, 1)));
    BOOST_TEST((e.names() == std::set<std::string>{"latency_ms", "skipped_frames"}));
    RequireExpr p("not (latency_ms > 2 * 3 + 1) || skipped_frames != 0", kFigures);
    BOOST_TEST(p.holds(figures(7, 0)));
    BOOST_TEST(!p.holds(figures(7.5, 0)));
    BOOST_TEST(p.holds(figures(7.5, 2)));
    BOOST_TEST(RequireExpr("-latency_ms < -1e1", kFigures).holds(figures(11, 0)));
    for (const char* bad : {"latency_ms <=", "latency_ms", "latency_ms <= 3 and 4", "latncy_ms < 3", "(latency_ms < 3",
                            "latency_ms < 3 $", "latency_ms < 3 < 4", ""}) {
        BOOST_TEST_CONTEXT(bad) { BOOST_CHECK_THROW(RequireExpr(bad, kFigures), std::invalid_argument); }
    }
    try {
        RequireExpr("latency_ms < 3 and latncy_ms < 4", kFigures);
    } catch (const std::invalid_argument& e) {
        BOOST_TEST(std::string(e.what()).find("column 20: unknown figure 'latncy_ms'") != std::string::npos, e.what());
    }
}

BOOST_AUTO_TEST_CASE(bad_specs_name_file_line_and_key) {
    const std::pair<std::string, std::string> cases[] = {
        {"grid:\n  clock.hz: []\n", ":3: grid.clock.hz: empty list"},
        {"grid:\n  clock.hz: {from: 2e8, to: 1e8, step: 1e7}\n", ":3: grid.clock.hz: bounds reversed"},
        {"grid:\n  clock.hz: {from: 1e8, to: 2e8, step: 0}\n", ":3: grid.clock.hz.step"},
        {"grid:\n  clok.hz: [1e8]\n", ":3: grid: unknown parameter 'clok.hz'"},
        {"grid:\n  clock.hz: [1e8]\ncolour: red\n", ":4: unknown key 'colour'"},
        {"grid:\n  clock.hz: [1e3]\n", "clock.hz"},  // out of the parameter's range
        {"random: {samples: 3, seed: 1, ranges: {bus.max_outstanding: [200, 10]}}\n", "bounds reversed"},
        {"random: {samples: 0, ranges: {bus.max_outstanding: [1, 10]}}\n", "random.samples"},
        {"grid: {clock.hz: [1e8]}\nobjectives: [speed]\n", ":3: objectives: unknown figure 'speed'"},
        {"grid: {clock.hz: [1e8]}\noutputs: [report, pictures]\n", ":3: outputs: 'pictures' is no output"},
        {"find: {parameter: clock.hz, min: 4e8, max: 5e7, tolerance: 1e6, require: \"latency_ms < 3\"}\n",
         ":2: find: bounds reversed"},
        {"find: {parameter: clock.hz, min: 5e7, max: 4e8, tolerance: 1e6, require: \"latency_ms <\"}\n",
         ":2: find.require"},
        {"find: {parameter: clock.hz, min: 5e7, max: 4e8, tolerance: 1e6, require: \"fps > 60\"}\n",
         "unknown figure 'fps'"},
        {"find: {parameter: timing.style, min: 1, max: 2, tolerance: 1, require: \"latency_ms < 3\"}\n",
         "is not numeric"},
        {"set: {clock.hz: 1e8}\ngrid: {clock.hz: [1e8]}\n", "both fixed (set) and varied"},
        {"grid: {clock.hz: [1e8]}\nobjectives: [peak_powr_w]\n", "did you mean 'peak_power_w'"},
        {"grid: {clock.hz: [1e8]}\nobjectives: [frames.latency_ms]\n", ":3: objectives: unknown figure"},
        {"grid: {clock.hz: [1e8]}\nobjectives: [scenario]\n", "'scenario' is not a number"},
        {"grid: {clock.hz: [1e8]}\nslurm: {time: soon}\n", ":3: slurm.time: 'soon'"},
        {"grid: {clock.hz: [1e8]}\nslurm: {partition: \"a b\"}\n", ":3: slurm.partition"},
        {"grid: {clock.hz: [1e8]}\nslurm: {cpus_per_task: 0}\n", ":3: slurm.cpus_per_task"},
        {"grid: {clock.hz: [1e8]}\nslurm: {sbatch_args: [\"--array=1-3\"]}\n", "orbvp sets the array"},
        {"grid: {clock.hz: [1e8]}\nslurm: {sbatch_args: [qos]}\n", "expected an sbatch option"},
        {"grid: {clock.hz: [1e8]}\nslurm: {partiton: a}\n", "unknown key 'slurm.partiton' (did you mean 'partition'?)"},
        {"grid: {clock.hz: [1e8]}\nsweep: {}\n", "unknown key 'sweep'"},
        {"objectives: [latency_ms]\n", "expected 'grid', 'random' or 'find'"},
    };
    int i = 0;
    for (const auto& [body, needle] : cases) {
        const std::string path = write_spec("bad" + std::to_string(i++) + ".yaml", body);
        BOOST_TEST_CONTEXT(body) {
            try {
                const SweepSpec s = load_sweep_spec(path);
                s.points();
                BOOST_ERROR("accepted");
            } catch (const ParamError& e) {
                BOOST_TEST(std::string(e.what()).find(needle) != std::string::npos, e.what());
                BOOST_TEST(std::string(e.what()).find(fs::path(path).filename().string()) != std::string::npos,
                           e.what());
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(grid_and_random_points) {
    const SweepSpec s = load_sweep_spec(write_spec("grid.yaml",
                                                   "set: {camera.fps: 60}\ngrid:\n  clock.hz: [100e6, 203e6]\n  "
                                                   "fast.threshold: {from: 10, to: 30, step: 10}\n"
                                                   "random: {samples: 4, seed: 7, ranges: {bus.max_outstanding: [10, "
                                                   "200], timing.quantum_ns: [100, 900]}}\n"));
    BOOST_TEST((s.varied_keys() ==
                std::vector<std::string>{"clock.hz", "fast.threshold", "bus.max_outstanding", "timing.quantum_ns"}));
    const auto pts = s.points();
    BOOST_REQUIRE(pts.size() == 2u * 3u * 4u);
    BOOST_TEST(pts[0].values[0].second == "100000000");
    BOOST_TEST(pts[0].values[1].second == "10");
    BOOST_TEST(pts[4].values[1].second == "20");  // first key outermost, samples innermost
    BOOST_TEST(pts[12].values[0].second == "203000000");
    BOOST_TEST(pts[0].sets().front() == "camera.fps=60");
    std::set<std::string> hashes;
    for (const auto& p : pts) {
        hashes.insert(p.hash);
        const long lat = std::stol(p.values[2].second);
        BOOST_TEST((lat >= 10 && lat <= 200));
        BOOST_TEST(p.values[2].second.find('.') == std::string::npos);  // an integer parameter draws integers
        const double q = std::stod(p.values[3].second);
        BOOST_TEST((q >= 100 && q <= 900));
    }
    BOOST_TEST(hashes.size() == pts.size());
    // The same samples in every grid cell, and the same draws from the same seed.
    BOOST_TEST(pts[0].values[2].second == pts[4].values[2].second);
    const auto again = load_sweep_spec(s.path).points();
    for (std::size_t i = 0; i < pts.size(); ++i) BOOST_TEST(pts[i].hash == again[i].hash);
    BOOST_TEST(pts[0].values[2].second != pts[1].values[2].second);
}

BOOST_AUTO_TEST_CASE(streamed_levels_keys_are_accepted) {
    // The streamed structure's keys: fixed in `set`, its FIFO depth swept.
    const SweepSpec s = load_sweep_spec(write_spec("streamed.yaml",
                                                   "set: {input.path: ddr_stream, schedule.levels: streamed}\ngrid:\n  "
                                                   "stream.buffer_lines: [4, 8]\n"
                                                   "  stream.writeback_lines: [1, 2]\n"));
    const auto pts = s.points();
    BOOST_REQUIRE(pts.size() == 4u);
    BOOST_TEST(pts[0].sets().front() == "input.path=ddr_stream");
    BOOST_TEST(pts[3].values[0].second == "8");
    BOOST_CHECK_THROW(load_sweep_spec(write_spec("streamed_bad.yaml", "grid:\n  stream.buffer_lines: [2]\n")),
                      ParamError);
}

BOOST_AUTO_TEST_CASE(pareto_front) {
    SweepSpec s;
    auto rec = [](double latency, double energy, bool ok = true) {
        PointRecord r;
        r.result.ok = ok;
        r.completed_frames = 8;
        r.figures = figures(latency, 0);
        r.figures["energy_per_frame_mj"] = energy;
        r.figures["throughput_fps"] = 1000 / latency;
        return r;
    };
    std::vector<PointRecord> rs{rec(1, 5), rec(2, 2), rec(3, 1), rec(3, 3), rec(0.5, 0.5, false), rec(2, 2)};
    mark_pareto(rs, {"latency_ms", "energy_per_frame_mj"});
    const bool expected[] = {true, true, true, false, false, true};
    for (std::size_t i = 0; i < rs.size(); ++i) BOOST_TEST(rs[i].pareto == expected[i], "point " << i);
    mark_pareto(rs, {"throughput_fps"});  // maximized
    BOOST_TEST(rs[0].pareto);
    BOOST_TEST(!rs[1].pareto);
}

BOOST_AUTO_TEST_CASE(a_point_that_completed_no_frame_is_on_no_front_and_meets_no_requirement) {
    // Every frame timed out: its "latency" 0 is an average over nothing.
    PointRecord done, none;
    done.result.ok = none.result.ok = true;
    done.completed_frames = 8;
    done.figures = figures(10, 0);
    none.figures = figures(0, 5);
    std::vector<PointRecord> rs{done, none};
    mark_pareto(rs, {"latency_ms"});
    BOOST_TEST(rs[0].pareto);
    BOOST_TEST(!rs[1].pareto);
    // Below 100 MHz the driver times out on every frame: the bisection still answers, monotone.
    const SweepSpec s = load_sweep_spec(write_spec("find_to.yaml",
                                                   "find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, "
                                                   "require: \"latency_ms <= 16.7\"}\n"));
    FunctionBackend b;
    b.f = [](double clock) { return figures(clock < 1e8 ? 0 : 3e9 / clock, 0); };
    b.completed = [](double clock) { return clock < 1e8 ? 0 : 8; };
    const FindOutcome o = run_find(s, b, 2);
    BOOST_REQUIRE(o.answered);
    BOOST_TEST(o.answer["monotone"].get<bool>());
    BOOST_TEST(o.answer["value"].get<double>() - 3e9 / 16.7 <= 1e6);
}

BOOST_AUTO_TEST_CASE(bisection_finds_the_smallest_value) {
    // latency = 3e9 / clock (ms), a deadline of 16.7 ms: the answer is 3e9 / 16.7 = 179.64 MHz.
    const SweepSpec s = load_sweep_spec(write_spec("find.yaml",
                                                   "find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, "
                                                   "require: \"skipped_frames == 0 and latency_ms <= 16.7\"}\n"));
    for (unsigned probes : {1u, 2u, 5u}) {
        FunctionBackend b;
        b.f = [](double clock) { return figures(3e9 / clock, 0); };
        const FindOutcome o = run_find(s, b, probes);
        BOOST_TEST_CONTEXT("probes " << probes) {
            BOOST_REQUIRE(o.answered);
            const double v = o.answer["value"].get<double>();
            BOOST_TEST(v >= 3e9 / 16.7);
            BOOST_TEST(v - 3e9 / 16.7 <= 1e6);
            BOOST_TEST(o.answer["monotone"].get<bool>());
            BOOST_TEST(o.records.size() == std::size_t(b.calls));
            for (std::size_t i = 1; i < o.records.size(); ++i)  // in parameter order
                BOOST_TEST(std::stod(o.records[i - 1].point.values[0].second) <
                           std::stod(o.records[i].point.values[0].second));
        }
    }
    FunctionBackend never;
    never.f = [](double clock) { return figures(3e11 / clock, 0); };
    const FindOutcome none = run_find(s, never, 2);
    BOOST_TEST(!none.answered);
    BOOST_TEST(none.answer["reason"].get<std::string>().find("no value in") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(non_monotone_bisection_is_reported) {
    const SweepSpec s = load_sweep_spec(write_spec("find_nm.yaml",
                                                   "find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, "
                                                   "require: \"latency_ms <= 16.7\"}\n"));
    FunctionBackend b;  // latency falls with the clock but has a bump around 300 MHz
    b.f = [](double clock) { return figures(3e9 / clock + (std::abs(clock - 3e8) < 4e7 ? 5 : 0), 0); };
    const FindOutcome o = run_find(s, b, 4);
    BOOST_TEST(!o.answered);
    BOOST_TEST(!o.answer["monotone"].get<bool>());
    BOOST_TEST(o.answer["value"].is_null());
    BOOST_TEST(o.answer["reason"].get<std::string>().find("not monotone in clock.hz: latency_ms") != std::string::npos,
               o.answer["reason"]);
}

BOOST_AUTO_TEST_CASE(any_number_of_the_report_is_a_figure) {
    // Short names are summary's or resources.total's; dotted paths reach every number.
    for (const char* ok : {"latency_ms", "peak_power_w", "m20k_blocks", "m20k_bytes", "simulation_ms_per_frame",
                           "modules.dma.stall_cycles", "modules.descriptor.stall_cycles_by_cause.detection",
                           "memory.ddr_row_conflicts", "summary.energy_breakdown_mj.full_rate.device_static",
                           "resources.blocks.ram1.m20k_blocks", "buffering.stream_hold_cycles_per_frame"})
        BOOST_TEST(report_figure_problem(ok) == "", ok);
    for (const char* bad : {"", "modules", "modules.dma", "frames.latency_ms", "summary..latency_ms", "orbvp_version"})
        BOOST_TEST(report_figure_problem(bad) != "", bad);
    const nlohmann::json rep = {{"summary", {{"peak_power_w", 3.5}, {"latency_ms", 2.0}}},
                                {"resources", {{"total", {{"m20k_blocks", 293}}}}},
                                {"modules", {{"dma", {{"stall_cycles", 7}}}}}};
    BOOST_TEST(report_figure(rep, "peak_power_w") == 3.5);
    BOOST_TEST(report_figure(rep, "m20k_blocks") == 293);
    BOOST_TEST(report_figure(rep, "modules.dma.stall_cycles") == 7);
    BOOST_CHECK_THROW(report_figure(rep, "modules.ram1.port_conflicts"), std::out_of_range);  // no such block here

    const SweepSpec s = load_sweep_spec(write_spec("more.yaml",
                                                   "find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, "
                                                   "require: \"peak_power_w < 4 and modules.dma.stall_cycles >= 0 and "
                                                   "latency_ms < 9\"}\n"
                                                   "objectives: [m20k_blocks, latency_ms]\n"));
    std::vector<std::string> columns = sweep_figures();
    for (const char* extra : {"m20k_blocks", "modules.dma.stall_cycles", "peak_power_w"}) columns.push_back(extra);
    BOOST_TEST(s.figures() == columns);
    BOOST_TEST(s.find->require.holds({{"peak_power_w", 3}, {"modules.dma.stall_cycles", 0}, {"latency_ms", 1}}));
}

BOOST_AUTO_TEST_CASE(a_point_that_completed_no_frame_is_failed_with_its_reason_and_no_figures) {
    const SweepSpec s = load_sweep_spec(write_spec("noframe.yaml",
                                                   "grid: {clock.hz: [50e6, 203e6]}\n"
                                                   "objectives: [latency_ms, peak_power_w]\n"));
    nlohmann::json summary = nlohmann::json::object();
    for (const auto& f : s.figures()) summary[f] = 1.0;
    summary["latency_ms"] = 0.0;  // an average over nothing
    summary["skipped_frames"] = 2.0;
    nlohmann::json none = {{"summary", summary},
                           {"resources", {{"total", summary}}},
                           {"frames", {{{"status", "timeout"}}, {{"status", "timeout"}}, {{"status", "error"}}}}};
    nlohmann::json good = none;
    good["frames"] = {{{"status", "ok"}}};
    good["summary"]["latency_ms"] = 4.0;
    const auto pts = s.points();
    std::vector<PointRecord> rs(2);
    for (int i = 0; i < 2; ++i) {
        rs[i].point = pts[i];
        rs[i].result.ok = true;
        rs[i].result.report = i == 0 ? none : good;
        rs[i].run_dir = "runs/" + pts[i].hash;
        read_figures(rs[i], s.figures());
    }
    BOOST_TEST(!rs[0].completed());
    BOOST_TEST(rs[0].figures.empty());
    BOOST_TEST(rs[0].error() ==
               "no frame completed (1 error, 2 timeout, 2 skipped by the camera): no per-frame figures");
    BOOST_TEST(rs[1].completed());
    mark_pareto(rs, s.objectives);
    BOOST_TEST(!rs[0].pareto);
    BOOST_TEST(rs[1].pareto);
    const std::string csv = results_csv(s, rs);
    BOOST_TEST(csv.find("50000000,,,,,,,,,,,,,0,failed,runs/") != std::string::npos, csv);
    BOOST_TEST(csv.find(",peak_power_w,pareto,status,run_dir\n") != std::string::npos, csv);
    const nlohmann::json j = results_json(s, rs);
    BOOST_TEST(j["points"][0]["status"] == "failed");
    BOOST_TEST(j["points"][0]["figures"].empty());
    BOOST_TEST(j["points"][0]["error"].get<std::string>().find("no frame completed") == 0);
    BOOST_TEST(!j["points"][0].contains("exit_code"));
    BOOST_TEST(j["points"][1]["figures"]["peak_power_w"] == 1.0);
}

BOOST_AUTO_TEST_CASE(slurm_options_from_the_spec_and_the_command_line) {
    const SweepSpec s = load_sweep_spec(write_spec("slurm.yaml",
                                                   "grid: {clock.hz: [1e8]}\nslurm: {partition: batch, account: "
                                                   "vision, time: \"0:30:00\", "
                                                   "cpus_per_task: 2, sbatch_args: [\"--qos=low\"]}\n"));
    BOOST_TEST(s.slurm.problem() == "");
    SlurmOptions cli;
    cli.time = "2-00";
    cli.sbatch_args = {"--mem=2G"};
    const SlurmOptions o = s.slurm.overridden_by(cli);
    BOOST_TEST((o.sbatch_arguments() == std::vector<std::string>{"--partition=batch", "--account=vision", "--time=2-00",
                                                                 "--cpus-per-task=2", "--qos=low", "--mem=2G"}));
    for (const char* t : {"30", "30:00", "1:30:00", "2-0", "2-12:30", "2-12:30:15", "UNLIMITED"})
        BOOST_TEST(slurm_option_problem("time", t) == "", t);
    for (const char* t : {"", "1h", "1:2:3:4", "-1", "1:30\n#SBATCH --x"})
        BOOST_TEST(slurm_option_problem("time", t) != "", t);
    for (const char* a : {"-ofoo", "--output=x", "--chdir=/", "-W", "--parsable", "--array=0-3", "", "x"})
        BOOST_TEST(slurm_option_problem("sbatch_args", a) != "", a);
    BOOST_TEST(slurm_option_problem("sbatch_args", "--exclusive") == "");
}
