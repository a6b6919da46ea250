// `orbvp sweep` as a user runs it, on real frames: results.csv's columns and figures equal to the
// runs' report.json, plots, failing points recorded, re-runs reusing finished points, the same
// results from the same spec, a deadline question answered, and bad specs refused before
// anything runs.
#define BOOST_TEST_MODULE test_sweep_cli
#include "tlm/testing/sc_test_main.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::CommandSuite sweep(ORBVP_BIN, "sweep", "sweep_cli");
const orbvp::test::ScratchDir& tmp() { return sweep.scratch; }

// Two real frames, so that each point is a short run.
std::string two_frames() {
    static const std::string path = [] {
        const std::string p = tmp() / "two.yaml";
        std::ofstream(p) << "frames:\n  files:\n    - " << orbvp::test::bundled_frame(0) << "\n    - "
                         << orbvp::test::bundled_frame(1) << "\nparameters:\n  camera.fps: 30\n";
        return p;
    }();
    return path;
}

std::string write_spec(const std::string& name, const std::string& body) {
    const std::string p = tmp() / name;
    std::ofstream(p) << "scenario: two.yaml\n" << body;  // relative to the spec file
    return p;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(slurp(p));
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::stringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
}

}  // namespace

BOOST_AUTO_TEST_CASE(grid_sweep_results_plots_and_reuse) {
    two_frames();
    const std::string spec = write_spec("grid.yaml",
                                        "set: {camera.fps: 60}\n"
                                        "grid:\n  clock.hz: [100e6, 203e6]\n  fast.threshold: {from: 20, to: 30, step: "
                                        "10}\n"
                                        "objectives: [latency_ms, energy_per_frame_mj, aluts]\n");
    const fs::path out = tmp().dir / "grid_out";
    const auto r = sweep(spec + " -o " + out.string() + " -j 2");
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    BOOST_TEST(r.err.find("sweep: 4/4") != std::string::npos, r.err);  // not a terminal: plain lines
    const auto rows = read_csv(out / "results.csv");
    BOOST_REQUIRE(rows.size() == 5u);
    const std::vector<std::string> header{
        "clock.hz",           "fast.threshold", "latency_ms", "throughput_fps", "sustained_fps", "energy_per_frame_mj",
        "avg_power_w",        "aluts",          "registers",  "bram_bytes",     "dsps",          "skipped_frames",
        "features_per_frame", "pareto",         "status",     "run_dir"};
    BOOST_TEST(rows[0] == header, boost::test_tools::per_element());
    BOOST_TEST(rows[1][0] == "100000000");
    BOOST_TEST(rows[1][1] == "20");
    BOOST_TEST(rows[2][1] == "30");
    BOOST_TEST(rows[3][0] == "203000000");
    int front = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        BOOST_TEST(rows[i][column(header, "status")] == "ok");
        front += rows[i][column(header, "pareto")] == "1";
        // The figures are the run's own report.json, and the run had the point's parameters.
        const auto rep = nlohmann::json::parse(slurp(out / rows[i][column(header, "run_dir")] / "report.json"));
        BOOST_TEST(rep["parameters"]["clock.hz"].get<double>() == std::stod(rows[i][0]));
        BOOST_TEST(rep["parameters"]["fast.threshold"].get<int>() == std::stoi(rows[i][1]));
        BOOST_TEST(rep["parameters"]["camera.fps"].get<double>() == 60.0);
        BOOST_TEST(std::stod(rows[i][column(header, "latency_ms")]) == rep["summary"]["latency_ms"].get<double>(),
                   boost::test_tools::tolerance(1e-8));
        BOOST_TEST(std::stod(rows[i][column(header, "aluts")]) == rep["resources"]["total"]["aluts"].get<double>());
        BOOST_TEST(std::stod(rows[i][column(header, "sustained_fps")]) == rep["summary"]["sustained_fps"].get<double>(),
                   boost::test_tools::tolerance(1e-8));
        // A point writes what a row needs (the spec names no outputs: report.json, trace.csv).
        std::set<std::string> files;
        for (const auto& e : fs::directory_iterator(out / rows[i][column(header, "run_dir")]))
            files.insert(e.path().filename().string());
        BOOST_TEST((files == std::set<std::string>{".orbvp-output", "report.json", "trace.csv"}));
    }
    // The points decoded each frame file once between them, into the sweep's frame cache.
    std::size_t cached = 0;
    for (const auto& e : fs::directory_iterator(out / "frame-cache")) cached += e.path().extension() == ".gray";
    BOOST_TEST(cached == 2u);
    // Higher threshold: fewer features, less latency; higher clock: less latency. The corner
    // (203 MHz, 30) dominates on latency and energy at equal ALUTs.
    BOOST_TEST(front == 1);
    BOOST_TEST(rows[4][column(header, "pareto")] == "1");
    for (const char* png : {"pareto.png", "clock.hz.png", "fast.threshold.png"}) {
        BOOST_TEST_CONTEXT(png) {
            BOOST_REQUIRE(fs::is_regular_file(out / png));
            BOOST_TEST(slurp(out / png).substr(1, 3) == "PNG");
        }
    }
    const auto json = nlohmann::json::parse(slurp(out / "results.json"));
    BOOST_TEST(json["points"].size() == 4u);
    BOOST_TEST(json["points"][0]["parameters"]["clock.hz"] == "100000000");

    // Again into the same folder: every point reused, nothing re-run, the same table.
    const auto report0 = fs::last_write_time(out / rows[1][column(header, "run_dir")] / "report.json");
    const auto again = sweep(spec + " -o " + out.string());
    BOOST_REQUIRE_MESSAGE(again.code == 0, again.output());
    BOOST_TEST(again.err.find("reused") != std::string::npos);
    BOOST_TEST((fs::last_write_time(out / rows[1][column(header, "run_dir")] / "report.json") == report0));
    BOOST_TEST((read_csv(out / "results.csv") == rows));

    // From scratch into another folder: the same results.csv, byte for byte.
    const fs::path out2 = tmp().dir / "grid_out2";
    BOOST_REQUIRE(sweep(spec + " -o " + out2.string() + " -j 1").code == 0);
    BOOST_TEST(slurp(out2 / "results.csv") == slurp(out / "results.csv"));
}

BOOST_AUTO_TEST_CASE(failing_point_is_recorded_and_the_sweep_goes_on) {
    two_frames();
    // 64-pixel-wide line buffers cannot take the VGA frames: that run refuses them.
    const std::string spec = write_spec("fail.yaml", "grid:\n  frame.max_width: [64, 640]\n");
    const fs::path out = tmp().dir / "fail_out";
    const auto r = sweep(spec + " -o " + out.string());
    BOOST_TEST(r.code == 1, r.output());
    const auto rows = read_csv(out / "results.csv");
    BOOST_REQUIRE(rows.size() == 3u);
    BOOST_TEST(rows[1][column(rows[0], "status")] == "failed");
    BOOST_TEST(rows[1][column(rows[0], "latency_ms")] == "");
    BOOST_TEST(rows[2][column(rows[0], "status")] == "ok");
    const auto json = nlohmann::json::parse(slurp(out / "results.json"));
    BOOST_TEST(json["points"][0]["error"].get<std::string>().find("does not fit the platform") != std::string::npos);
    BOOST_TEST(json["points"][0]["exit_code"] == 2);
}

BOOST_AUTO_TEST_CASE(a_point_with_no_completed_frame_is_failed_and_any_figure_is_an_objective) {
    two_frames();
    // A 2 ms interrupt timeout ends both frames (each takes 4.3 ms; the platform refuses a timeout
    // below its 1.5 ms bound): no frame completes.
    const std::string spec = write_spec("noframe.yaml",
                                        "grid:\n  driver.irq_timeout_ms: [2, 50]\n"
                                        "objectives: [latency_ms, peak_power_w, m20k_blocks, "
                                        "modules.dma.stall_cycles]\n");
    const fs::path out = tmp().dir / "noframe_out";
    const auto r = sweep(spec + " -o " + out.string());
    BOOST_TEST(r.code == 1, r.output());
    const auto rows = read_csv(out / "results.csv");
    BOOST_REQUIRE(rows.size() == 3u);
    for (const char* f : {"latency_ms", "peak_power_w", "m20k_blocks", "modules.dma.stall_cycles", "status"}) {
        BOOST_TEST_CONTEXT(f) {
            BOOST_REQUIRE(column(rows[0], f) < rows[0].size());
            BOOST_TEST(rows[1][column(rows[0], f)] == (std::string(f) == "status" ? "failed" : ""));
        }
    }
    BOOST_TEST(rows[1][column(rows[0], "pareto")] == "0");
    BOOST_TEST(rows[2][column(rows[0], "status")] == "ok");
    BOOST_TEST(rows[2][column(rows[0], "pareto")] == "1");
    const auto json = nlohmann::json::parse(slurp(out / "results.json"));
    BOOST_TEST(json["points"][0]["error"] == "no frame completed (2 timeout): no per-frame figures");
    BOOST_TEST(json["points"][0]["figures"].empty());
    const auto report =
        nlohmann::json::parse(slurp(out / json["points"][1]["run_dir"].get<std::string>() / "report.json"));
    BOOST_TEST(json["points"][1]["figures"]["peak_power_w"] == report["summary"]["peak_power_w"]);
    BOOST_TEST(json["points"][1]["figures"]["m20k_blocks"] == report["resources"]["total"]["m20k_blocks"]);
    BOOST_TEST(json["points"][1]["figures"]["modules.dma.stall_cycles"] == report["modules"]["dma"]["stall_cycles"]);
}

BOOST_AUTO_TEST_CASE(slurm_options_reach_the_job_script_and_sbatch) {
    two_frames();
    // A stand-in sbatch that keeps its arguments and answers with a job id, as --parsable does.
    const fs::path bin = tmp().dir / "fake_bin";
    fs::create_directories(bin);
    std::ofstream(bin / "sbatch") << "#!/bin/sh\nprintf '%s\\n' \"$@\" > \"" << (tmp().dir / "sbatch_args.txt").string()
                                  << "\"\necho 4242\n";
    fs::permissions(bin / "sbatch", fs::perms::owner_all);
    const std::string spec = write_spec("slurm.yaml",
                                        "grid:\n  clock.hz: [100e6, 203e6]\n"
                                        "slurm: {partition: batch, account: vision, time: \"0:30:00\", "
                                        "sbatch_args: [\"--qos=low\"]}\n");
    const fs::path out = tmp().dir / "slurm_out";
    const auto r = orbvp::test::run_program("env",
                                            "PATH=" + bin.string() + ":/usr/bin:/bin " + ORBVP_BIN + " sweep " + spec +
                                                " -o " + out.string() +
                                                " --backend slurm --no-wait --time 2-00 --cpus-per-task 2 "
                                                "--sbatch-arg=--mem=2G",
                                            tmp());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    BOOST_TEST(r.out.find("Slurm job 4242 submitted") != std::string::npos, r.output());
    const std::string script = slurp(out / "slurm" / "batch0.sbatch");
    BOOST_TEST(script.find(" sweep-task\n#SBATCH --job-name=orbvp-sweep\n") != std::string::npos, script);
    // The spec's options, the command line's time and CPUs over the spec's, the extra arguments
    // after the spec's, then the job script and its batch.
    const std::string args = slurp(tmp().dir / "sbatch_args.txt");
    BOOST_TEST(args.find("--array=0-1\n") != std::string::npos, args);
    BOOST_TEST(args.find("\n--partition=batch\n--account=vision\n--time=2-00\n--cpus-per-task=2\n--qos=low\n"
                         "--mem=2G\n" +
                         (out / "slurm" / "batch0.sbatch").string() + "\n") != std::string::npos,
               args);
    // Refused before anything is submitted: a bad time, options without the Slurm backend.
    for (const char* bad :
         {"--backend slurm --time soon", "--partition batch", "--backend slurm --sbatch-arg=--wait"}) {
        BOOST_TEST_CONTEXT(bad) {
            const auto b = sweep(spec + " -o " + (tmp().dir / "slurm_bad").string() + " " + bad);
            BOOST_TEST(b.code == 2, b.output());
            BOOST_TEST(!fs::exists(tmp().dir / "slurm_bad"));
        }
    }
}

BOOST_AUTO_TEST_CASE(deadline_question) {
    two_frames();
    // The slowest clock at which the two frames take at most 8 ms each and none is dropped.
    const std::string spec = write_spec("find.yaml",
                                        "find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 2e6, "
                                        "require: \"skipped_frames == 0 and latency_ms <= 8\"}\n");
    const fs::path out = tmp().dir / "find_out";
    const auto r = sweep(spec + " -o " + out.string() + " -j 2");
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    const auto answer = nlohmann::json::parse(slurp(out / "answer.json"));
    BOOST_REQUIRE(answer["value"].is_number());
    const double value = answer["value"].get<double>();
    BOOST_TEST(answer["monotone"].get<bool>());
    const auto rows = read_csv(out / "results.csv");
    BOOST_TEST(rows[0][0] == "clock.hz");
    BOOST_TEST(rows.size() - 1 == answer["evaluations"].get<std::size_t>());
    // Every evaluated point is there; the answer meets the deadline, the best failing point
    // below it is within the tolerance.
    double below = 0;
    bool answer_row = false;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::string cell = rows[i][column(rows[0], "latency_ms")];
        const double clock = std::stod(rows[i][0]), latency = cell.empty() ? 1e9 : std::stod(cell);  // no frame done
        if (clock == value) {
            answer_row = true;
            BOOST_TEST(latency <= 8.0);
        }
        if (latency > 8.0) below = std::max(below, clock);
    }
    BOOST_TEST(answer_row);
    BOOST_TEST(value > below);
    BOOST_TEST(value - below <= 2e6);
}

BOOST_AUTO_TEST_CASE(bad_spec_refused_before_anything_runs) {
    two_frames();
    for (const auto& [name, body, needle] :
         {std::tuple<std::string, std::string, std::string>{"empty.yaml", "grid:\n  clock.hz: []\n",
                                                            "empty.yaml:3: grid.clock.hz: empty list"},
          {"req.yaml",
           "find: {parameter: clock.hz, min: 5e7, max: 4e8, tolerance: 1e6, require: \"latency_ms << 3\"}\n",
           "req.yaml:2: find.require"},
          {"unknown.yaml", "grid:\n  clock.hz: [1e8]\nsamples: 3\n", "unknown.yaml:4: unknown key 'samples'"}}) {
        BOOST_TEST_CONTEXT(name) {
            const fs::path out = tmp().dir / ("bad_" + name);
            const auto r = sweep(write_spec(name, body) + " -o " + out.string());
            BOOST_TEST(r.code == 2);
            BOOST_TEST(r.err.find(needle) != std::string::npos, r.err);
            BOOST_TEST(!fs::exists(out));
        }
    }
}

BOOST_AUTO_TEST_CASE(sweep_outdir_protected_like_a_run_outdir) {
    two_frames();
    const std::string spec = write_spec("guard.yaml", "grid:\n  fast.threshold: [20]\n");
    // A folder orbvp did not write: refused before anything runs, the user's file untouched.
    const fs::path foreign = tmp().dir / "guard_foreign";
    fs::create_directories(foreign);
    std::ofstream(foreign / "notes.txt") << "mine\n";
    auto r = sweep(spec + " -o " + foreign.string());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("not an orbvp sweep output") != std::string::npos, r.err);
    BOOST_TEST(slurp(foreign / "notes.txt") == "mine\n");
    BOOST_TEST(std::distance(fs::directory_iterator(foreign), fs::directory_iterator()) == 1);
    // A run's OUTDIR is not a sweep's either.
    const fs::path run = tmp().dir / "guard_run";
    BOOST_REQUIRE(orbvp::test::run_program(ORBVP_BIN, "run " + two_frames() + " -o " + run.string(), tmp()).code == 0);
    r = sweep(spec + " -o " + run.string());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(fs::exists(run / "report.json"));
    BOOST_TEST(!fs::exists(run / "runs"));

    // Its own folder: marked, no temporary file left, and a re-run reuses the point.
    const fs::path out = tmp().dir / "guard";
    r = sweep(spec + " -o " + out.string() + " -j 1");
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    const auto marker = nlohmann::json::parse(slurp(out / ".orbvp-output"));
    BOOST_TEST(marker["written_by"] == "orbvp sweep");
    for (const auto& e : fs::recursive_directory_iterator(out))
        BOOST_TEST(e.path().filename().string().find(".orbvp-tmp.") == std::string::npos, e.path());
    for (const auto& e : fs::directory_iterator(out)) {
        const std::string name = e.path().filename().string();
        if (name == ".orbvp-output") continue;
        bool listed = false;
        for (const auto& f : marker["files"]) listed = listed || f == name;
        BOOST_TEST(listed, name << " listed in the marker");
    }
    BOOST_TEST(nlohmann::json::parse(slurp(out / "sweep.json")).contains("spec"));
    const std::string results = slurp(out / "results.csv");
    r = sweep(spec + " -o " + out.string() + " -j 1");
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    BOOST_TEST(slurp(out / "results.csv") == results);
    BOOST_TEST(r.output().find("reused") != std::string::npos, r.output());
    r = sweep(spec + " -o " + out.string() + " -q");  // errors only: no progress, no summary
    BOOST_TEST(r.code == 0);
    BOOST_TEST(r.output().empty(), r.output());

    // A file added to it (at the top or among the runs) is refused, and left alone.
    for (const fs::path& added : {out / "mine.txt", out / "runs" / "mine.txt"}) {
        std::ofstream(added) << "mine\n";
        r = sweep(spec + " -o " + out.string());
        BOOST_TEST(r.code == 2);
        BOOST_TEST(r.err.find("mine.txt") != std::string::npos, r.err);
        BOOST_TEST(slurp(added) == "mine\n");
        fs::remove(added);
    }
}
