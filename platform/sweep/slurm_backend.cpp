#include "platform/sweep/slurm_backend.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "platform/host/child_process.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/run/point_runner.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

std::vector<PointRecord> collect_points(const std::string& outdir, const std::vector<SweepPoint>& points,
                                        const std::vector<std::string>& figures) {
    std::vector<PointRecord> records(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        PointRecord& r = records[i];
        if (reuse_done_point(outdir, points[i], r, figures)) {
            r.reused = false;
            continue;
        }
        const std::string log = point_run_dir(outdir, points[i]) + ".log";
        r.result.error =
            fs::exists(log) ? last_line(log) : "not run (its Slurm task has not run it yet, or failed first)";
        if (r.result.error.empty()) r.result.error = "the run left no report.json (see " + log + ")";
    }
    return records;
}

std::vector<PointRecord> SlurmBackend::evaluate(const std::vector<SweepPoint>& points) {
    std::vector<SweepPoint> todo;
    for (const auto& p : points) {
        PointRecord r;
        if (!reuse_done_point(outdir_, p, r, figures)) todo.push_back(p);
    }
    if (!todo.empty()) {
        const fs::path dir = fs::absolute(fs::path(outdir_) / "slurm");
        fs::create_directories(dir);
        const std::string tag = batch_name + std::to_string(batches_++);
        nlohmann::json batch = {{"scenario", fs::absolute(scenario_).string()},
                                {"outdir", fs::absolute(outdir_).string()},
                                {"chunk", chunk_},
                                {"run_args", run_args_},
                                {"points", nlohmann::json::array()}};
        for (const auto& p : todo) batch["points"].push_back({{"hash", p.hash}, {"sets", p.sets()}});
        const std::string batch_file = (dir / (tag + ".json")).string();
        write_file(batch_file, batch.dump(1) + "\n");
        const std::string exe = self_executable();
        const std::string script = (dir / (tag + ".sbatch")).string();
        if (exe.size() > 200) throw std::runtime_error(exe + ": path too long for a job script's #! line");
        write_file(script, "#!" + exe + " sweep-task\n#SBATCH --job-name=orbvp-sweep\n");
        const int tasks = int((todo.size() + std::size_t(chunk_) - 1) / std::size_t(chunk_));
        std::vector<std::string> argv{"sbatch", "--parsable", "--array=0-" + std::to_string(tasks - 1),
                                      "--output=" + (dir / (tag + "_%a.log")).string(),
                                      "--chdir=" + fs::current_path().string()};
        if (wait_) argv.push_back("--wait");
        const std::vector<std::string> asked = options_.sbatch_arguments();
        argv.insert(argv.end(), asked.begin(), asked.end());
        argv.push_back(script);
        argv.push_back(batch_file);
        const std::string out = (dir / (tag + ".submit")).string();
        std::cerr << "sweep: " << todo.size() << " points in a Slurm job array of " << tasks << " tasks (" << chunk_
                  << " per task)" << (wait_ ? ", waiting" : "") << "\n";
        const ChildExit e = run_child(argv, out, out + ".err");
        std::istringstream id(last_line(out));
        std::getline(id, job_id_, ';');  // --parsable: "jobid[;cluster]"
        if (!e.error.empty() || (e.code != 0 && job_id_.empty()))
            throw std::runtime_error("sbatch failed: " + (e.error.empty() ? last_line(out + ".err") : e.error) +
                                     " (is Slurm running here? see " + out + ".err)");
        std::cerr << "sweep: Slurm job " << job_id_
                  << (wait_ ? " finished" : " submitted; collect with: orbvp sweep --collect " + outdir_) << "\n";
    }
    return collect_points(outdir_, points, figures);
}

int run_sweep_task(const std::string& batch_file) {
    try {
        std::ifstream in(batch_file);
        const nlohmann::json batch = nlohmann::json::parse(in);
        const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
        if (!id) throw std::runtime_error("SLURM_ARRAY_TASK_ID is not set: sweep-task runs inside a Slurm job array");
        const std::size_t task = std::stoul(id), chunk = batch.at("chunk").get<std::size_t>();
        const auto& points = batch.at("points");
        const std::string outdir = batch.at("outdir").get<std::string>(), scenario = batch.at("scenario");
        const std::vector<std::string> run_args = batch.value("run_args", std::vector<std::string>{});
        const char* cpus = std::getenv("SLURM_CPUS_PER_TASK");  // set when the job asked for --cpus-per-task
        const unsigned jobs = std::clamp(cpus ? unsigned(std::strtoul(cpus, nullptr, 10)) : 1u, 1u, 1024u);
        std::atomic<std::size_t> next{task * chunk};
        const std::size_t end = std::min(points.size(), (task + 1) * chunk);
        std::atomic<int> failed{0};
        std::mutex log;
        auto worker = [&] {
            for (std::size_t i; (i = next++) < end;) {
                const auto& p = points[i];
                const std::string hash = p.at("hash").get<std::string>();
                const PointResult r = run_point({scenario, p.at("sets").get<std::vector<std::string>>(),
                                                 (fs::path(outdir) / "runs" / hash).string(), "", run_args});
                const std::lock_guard<std::mutex> hold(log);
                std::printf("point %zu (%s): %s\n", i, hash.c_str(), r.ok ? "ok" : r.error.c_str());
                std::fflush(stdout);
                failed += r.ok ? 0 : 1;
            }
        };
        std::vector<std::thread> pool;
        for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
        return failed ? 1 : 0;
    } catch (const std::exception& e) {
        std::cerr << "orbvp sweep-task: " << batch_file << ": " << e.what() << "\n";
        return 2;
    }
}

}  // namespace orbvp
