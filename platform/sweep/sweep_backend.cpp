#include "platform/sweep/sweep_backend.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "platform/sweep/sweep_progress.hpp"

namespace orbvp {
namespace fs = std::filesystem;

bool reuse_done_point(const std::string& outdir, const SweepPoint& p, PointRecord& r,
                      const std::vector<std::string>& figures) {
    r.point = p;
    r.run_dir = (fs::path("runs") / p.hash).string();
    r.result.report = read_run_report(point_run_dir(outdir, p));
    if (r.result.report.is_null()) return false;
    r.result.ok = true;
    r.result.exit_code = 0;
    r.reused = true;
    read_figures(r, figures);
    if (r.result.ok) return true;
    r.result = PointResult();  // a report without today's figures: run the point again
    r.reused = false;
    return false;
}

std::vector<PointRecord> LocalBackend::evaluate(const std::vector<SweepPoint>& points) {
    std::vector<PointRecord> records(points.size());
    SweepProgress progress(points.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i; (i = next++) < points.size();) {
            PointRecord& r = records[i];
            if (!reuse_done_point(outdir_, points[i], r, figures)) {
                r.result = run_point({scenario_, points[i].sets(), point_run_dir(outdir_, points[i]), "", run_args_});
                read_figures(r, figures);
            }
            progress.done(r.run_dir + (r.completed() ? "" : ": " + r.error()), r.completed(), r.reused);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned j = 0; j < std::max(1u, jobs_); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    return records;
}

}  // namespace orbvp
