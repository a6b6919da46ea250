#include "platform/uncertainty/sweep_point_studies.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "platform/uncertainty/uncertainty_report.hpp"
#include "tlm/config/param_set.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

const std::string& studies_folder() {
    static const std::string f = "uncertainty";
    return f;
}

}  // namespace

void SweepPointStudies::plan(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::string& outdir) {
    outdir_ = outdir;
    interval_figures_ = spec.figures();
    study_figures_ = uncertainty_figures();
    for (const auto& f : interval_figures_)
        if (std::find(study_figures_.begin(), study_figures_.end(), f) == study_figures_.end())
            study_figures_.push_back(f);
    plans_.clear();
    for (const auto& p : points) {
        std::string named;
        for (const auto& [k, v] : p.values) named += (named.empty() ? "" : ", ") + k + "=" + v;
        try {
            plans_.push_back(plan_uncertainty(spec.scenario, std::size_t(spec.uncertainty.samples),
                                              spec.uncertainty.seed, outdir, p.sets(), false));
        } catch (const ParamError& e) {
            throw ParamError(spec.path + ": point {" + named + "}: uncertainty: " + e.what());
        }
        if (plans_.back().sampled.empty())
            throw ParamError(spec.path + ": point {" + named +
                             "}: uncertainty: no parameter has a range to sample (the point fixes every one)");
        // the study's nominal run is the point's own (the same scenario and --sets, the same hash)
        if (plans_.back().nominal.hash != p.hash)
            throw std::logic_error("sweep point " + p.hash + ": its study's nominal run is " +
                                   plans_.back().nominal.hash);
    }
}

std::vector<std::string> SweepPointStudies::outdir_names() const { return {studies_folder(), "tech"}; }

std::vector<SweepPoint> SweepPointStudies::runs() const {
    std::set<std::string> seen;
    for (const auto& plan : plans_) seen.insert(plan.nominal.hash);
    std::vector<SweepPoint> out;
    for (const auto& plan : plans_)
        for (const auto& p : plan.distinct_points())
            if (seen.insert(p.hash).second) out.push_back(p);
    return out;
}

void SweepPointStudies::write_inputs() const {
    for (const auto& plan : plans_) write_technology_files(plan);
}

void SweepPointStudies::finish(const std::vector<PointRecord>& runs, std::vector<PointRecord>& records) const {
    ReportsByHash reports;
    add_reports(runs, reports);
    add_reports(records, reports);
    for (std::size_t i = 0; i < plans_.size() && i < records.size(); ++i) {
        const nlohmann::json study = uncertainty_json(plans_[i], reports, study_figures_);
        PointRecord& r = records[i];
        r.study_dir = (fs::path(studies_folder()) / r.point.hash).string();
        const fs::path dir = fs::path(outdir_) / r.study_dir;
        fs::create_directories(dir);
        write_study_tables(dir.string(), study);
        r.intervals.clear();
        for (const auto& f : interval_figures_) {
            const nlohmann::json& j = study.at("figures").at(f);
            if (j.contains("p5"))
                r.intervals[f] = {j.at("p5").get<double>(), j.at("p50").get<double>(), j.at("p95").get<double>()};
        }
    }
}

}  // namespace orbvp
