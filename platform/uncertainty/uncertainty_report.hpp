// What an uncertainty study found, from its runs' reports: per figure the nominal value, the
// 5 %, 50 % and 95 % points of the samples, where the paper's value lies, and the assumptions
// ranked by the share of the figure's variance they explain (sensitivity.hpp), each with the
// figure at its range's two ends. uncertainty.json and uncertainty.md; no wall time in either, so
// the same seed gives the same files.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/sweep/sweep_results.hpp"
#include "platform/uncertainty/uncertainty_plan.hpp"

namespace orbvp {

// The figures a study reports, in order, read from a run's summary or resources.total.
const std::vector<std::string>& uncertainty_figures();

// The runs' reports by point hash (a failed run has none).
using ReportsByHash = std::map<std::string, nlohmann::json>;
// Adds the reports of the completed records (the sweep's runners') to `reports`.
void add_reports(const std::vector<PointRecord>& records, ReportsByHash& reports);

// `figures`: report_figures.hpp names (a sweep's objectives may add to the headline ones). A plan
// without a tornado (one_at_a_time off) has no `at_low`, `at_high` or `moves_it_alone`, and its
// ranking needs enough samples for the regression.
nlohmann::json uncertainty_json(const UncertaintyPlan& plan, const ReportsByHash& reports,
                                const std::vector<std::string>& figures = uncertainty_figures());

// Per figure, the values of the samples whose runs gave a report, in sample order.
std::map<std::string, std::vector<double>> figure_samples(const UncertaintyPlan& plan, const ReportsByHash& reports);

// The folder under OUTDIR where --against's study lies.
const std::string& against_folder();

// `against` of uncertainty.json: a's samples against b's, pair by pair (the same seed and size,
// so each assumption both sample took the same draw in both): per figure the probability that a's
// is below b's, and the 5/50/95 % points of the ratio a / b; the assumptions they share, and
// whether each pair's ranges agree (then its values are the same in both, not only its draws).
nlohmann::json comparison_json(const UncertaintyPlan& a, const ReportsByHash& a_reports, const UncertaintyPlan& b,
                               const ReportsByHash& b_reports);
std::string uncertainty_markdown(const nlohmann::json& study);

// Writes `dir`/uncertainty.json and `dir`/uncertainty.md of `study` (each whole or not at all),
// and `extra` (name, text) beside them.
void write_study_tables(const std::string& dir, const nlohmann::json& study,
                        const std::vector<std::pair<std::string, std::string>>& extra = {});

}  // namespace orbvp
