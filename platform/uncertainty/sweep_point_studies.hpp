// The uncertainty studies of a sweep's points (PointStudies, platform/sweep/point_studies.hpp).
// A point's study is `orbvp uncertainty SCENARIO --set <the point's values>` without the tornado:
// the same Latin hypercube (the same seed at every point, so that two points differ by their
// values, not by their draws), its runs beside the sweep's under OUTDIR/runs/, and its
// uncertainty.json and uncertainty.md under OUTDIR/uncertainty/<the point's hash>/.
#pragma once
#include <string>
#include <vector>

#include "platform/sweep/point_studies.hpp"
#include "platform/uncertainty/uncertainty_plan.hpp"

namespace orbvp {

class SweepPointStudies : public PointStudies {
public:
    void plan(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::string& outdir) override;
    std::vector<std::string> outdir_names() const override;
    std::vector<SweepPoint> runs() const override;
    void write_inputs() const override;
    void finish(const std::vector<PointRecord>& runs, std::vector<PointRecord>& records) const override;

private:
    std::string outdir_;
    std::vector<std::string> interval_figures_;  // the sweep's figures: results.csv's interval columns
    std::vector<std::string> study_figures_;     // the headline figures, then the sweep's others
    std::vector<UncertaintyPlan> plans_;         // [point]
};

}  // namespace orbvp
