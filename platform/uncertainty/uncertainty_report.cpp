#include "platform/uncertainty/uncertainty_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/report/report_figures.hpp"
#include "platform/uncertainty/latin_hypercube.hpp"
#include "platform/uncertainty/sensitivity.hpp"

namespace orbvp {

const std::vector<std::string>& uncertainty_figures() {
    static const std::vector<std::string> f{
        "latency_ms",  "throughput_fps", "sustained_fps", "energy_per_frame_mj", "energy_per_frame_camera_rate_mj",
        "avg_power_w", "aluts",          "registers",     "bram_bytes",          "dsps"};
    return f;
}

namespace {

std::optional<double> figure_of(const ReportsByHash& reports, const SweepPoint& p, const std::string& f) {
    const auto it = reports.find(p.hash);
    if (it == reports.end()) return std::nullopt;
    const nlohmann::json& s = it->second.at("summary");
    return s.contains(f) ? s.at(f).get<double>() : report_figure(it->second, f);  // a sweep's objective too
}

// A tornado run's figure: none when the plan has no tornado.
std::optional<double> end_figure(const ReportsByHash& reports, const std::vector<SweepPoint>& ends, std::size_t k,
                                 const std::string& f) {
    return k < ends.size() ? figure_of(reports, ends[k], f) : std::nullopt;
}

// uncertainty.md's rows: the headline figures in their order, then any other the study has.
std::vector<std::string> study_figures(const nlohmann::json& study) {
    std::vector<std::string> out = uncertainty_figures();
    for (const auto& [f, j] : study.at("figures").items())
        if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    return out;
}

nlohmann::json or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

// The linear fit's r2 from which SRC^2 is taken as the share of variance.
constexpr double kLinearEnough = 0.7;
constexpr int kDummies = 8;

std::string number(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

// uncertainty.md's short name of a figure's ranking method.
std::string ranked_by(const nlohmann::json& fig) {
    const std::string how = fig.value("ranking", "");
    return how.rfind("standardized", 0) == 0  ? "SRC²"
           : how.rfind("first-order", 0) == 0 ? "first-order"
           : how.rfind("swing", 0) == 0       ? "swing"
                                              : "-";
}

}  // namespace

void add_reports(const std::vector<PointRecord>& records, ReportsByHash& reports) {
    for (const auto& r : records)
        if (r.completed()) reports.emplace(r.point.hash, r.result.report);
}

nlohmann::json uncertainty_json(const UncertaintyPlan& plan, const ReportsByHash& reports,
                                const std::vector<std::string>& figure_names) {
    nlohmann::json assumptions = nlohmann::json::array(), fixed = nlohmann::json::array();
    for (const auto& a : plan.sampled)
        assumptions.push_back({{"key", a.key},
                               {"nominal", a.nominal},
                               {"low", a.low},
                               {"high", a.high},
                               {"unit", a.unit},
                               {"why", a.why},
                               {"range_from", a.origin},
                               {"technology", a.technology}});
    for (const auto& a : plan.fixed) fixed.push_back({{"key", a.key}, {"value", a.nominal}, {"why", a.why}});
    // The samples whose runs gave a report; the others are counted as failed.
    std::vector<std::size_t> ok;
    for (std::size_t i = 0; i < plan.samples.size(); ++i)
        if (reports.count(plan.samples[i].hash)) ok.push_back(i);
    // Beside the assumptions, kDummies columns that no run saw: the largest share the ranking
    // gives one of them is the noise floor, below which an assumption's share means nothing.
    std::vector<std::string> dummy_names;
    for (int d = 1; d <= kDummies; ++d) dummy_names.push_back("(dummy " + std::to_string(d) + ")");
    const auto dummies = latin_hypercube(plan.samples.size(), dummy_names, plan.seed);
    std::vector<std::vector<double>> x;
    for (std::size_t i : ok) {
        x.push_back(plan.values[i]);
        x.back().insert(x.back().end(), dummies[i].begin(), dummies[i].end());
    }
    const std::size_t columns = plan.sampled.size() + dummy_names.size();
    const auto nominal_report = reports.find(plan.nominal.hash);
    const nlohmann::json paper =
        nominal_report == reports.end()
            ? nlohmann::json::object()
            : nominal_report->second.at("summary").value("paper_targets", nlohmann::json::object());
    const bool tornado = !plan.at_low.empty() || plan.sampled.empty();
    nlohmann::json figures = nlohmann::json::object();
    for (const auto& f : figure_names) {
        nlohmann::json j = {{"nominal", or_null(figure_of(reports, plan.nominal, f))}};
        if (!ok.empty()) {
            std::vector<double> y;
            for (std::size_t i : ok) y.push_back(*figure_of(reports, plan.samples[i], f));
            const double p5 = quantile(y, 0.05), p50 = quantile(y, 0.5), p95 = quantile(y, 0.95);
            j.update({{"p5", p5}, {"p50", p50}, {"p95", p95}, {"min", quantile(y, 0)}, {"max", quantile(y, 1)}});
            const Regression r = standardized_regression(x, y);
            j["zero_width"] = !r.y_varies;
            if (!r.y_varies) j["note"] = "no assumption moves it: the interval has zero width";
            // A fit of k slopes needs well over k samples (at k + 1 it passes through every
            // one, r2 = 1 whatever the response); with fewer than 2 (k + 1) the ranking is the
            // tornado's one-at-a-time swing instead, and no share is given. Where the fit
            // explains less than kLinearEnough of the variance, SRC^2 misstates the shares (a
            // 1/t response), and the ranking is by first-order indices of the same samples.
            const bool regressed = ok.size() >= 2 * (columns + 1);
            const bool linear = regressed && r.r2 >= kLinearEnough;
            const std::vector<double> first = regressed ? first_order_indices(x, y) : std::vector<double>();
            j["linear_r2"] = regressed ? nlohmann::json(r.r2) : nlohmann::json();
            j["ranking"] = !r.y_varies              ? "none: nothing moves the figure"
                           : !regressed && !tornado ? "none: fewer than 2 x (assumptions + 1) samples, and no runs at "
                                                      "the range's ends"
                           : !regressed ? "swing between the range's ends (fewer than 2 x (assumptions + 1) samples)"
                           : linear     ? "standardized regression coefficients (linear_r2 >= 0.7): share = SRC^2"
                                        : "first-order indices (linear_r2 < 0.7, the response is not linear): share = "
                                          "Var(E[figure | assumption]) / Var(figure)";
            std::vector<double> weight(columns);
            for (std::size_t k = 0; k < weight.size(); ++k) {
                const auto lo = end_figure(reports, plan.at_low, k, f), hi = end_figure(reports, plan.at_high, k, f);
                weight[k] = linear ? r.src[k] * r.src[k] : regressed ? first[k] : lo && hi ? std::abs(*hi - *lo) : 0.0;
            }
            if (regressed && r.y_varies)
                j["noise_floor"] =
                    *std::max_element(weight.begin() + std::ptrdiff_t(plan.sampled.size()), weight.end());
            weight.resize(plan.sampled.size());
            // An assumption whose range's ends, the rest at their values, leave the figure as it
            // is cannot move it alone: a share the samples give it comes from its chance
            // correlation with a driver (a Latin hypercube does not decorrelate the columns), and
            // uncertainty.md marks it.
            std::vector<bool> moves(plan.sampled.size());
            for (std::size_t k = 0; k < moves.size(); ++k) {
                const auto lo = end_figure(reports, plan.at_low, k, f), hi = end_figure(reports, plan.at_high, k, f);
                const auto nom = figure_of(reports, plan.nominal, f);
                moves[k] = !(lo && hi && nom && *lo == *nom && *hi == *nom);
            }
            std::vector<std::size_t> order(plan.sampled.size());
            for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b) { return weight[a] > weight[b]; });
            nlohmann::json ranked = nlohmann::json::array();
            for (std::size_t k : order) {
                if (!r.y_varies || (!regressed && !tornado)) break;
                nlohmann::json a = {{"key", plan.sampled[k].key},
                                    {"src", regressed ? nlohmann::json(r.src[k]) : nlohmann::json()},
                                    {"first_order", regressed ? nlohmann::json(first[k]) : nlohmann::json()},
                                    {"variance_share", regressed ? nlohmann::json(weight[k]) : nlohmann::json()}};
                if (tornado)
                    a.update({{"moves_it_alone", bool(moves[k])},
                              {"at_low", or_null(end_figure(reports, plan.at_low, k, f))},
                              {"at_high", or_null(end_figure(reports, plan.at_high, k, f))}});
                ranked.push_back(a);
            }
            j["ranked"] = ranked;
            if (paper.contains(f)) {
                const double v = paper.at(f).get<double>();
                j["paper"] = {{"value", v},
                              {"position", v < p5    ? "below the 5 % point"
                                           : v > p95 ? "above the 95 % point"
                                                     : "inside"}};
            }
        }
        figures[f] = j;
    }
    return {{"scenario", plan.scenario},
            {"seed", plan.seed},
            {"sets", plan.sets},
            {"samples", plan.samples.size()},
            {"samples_failed", plan.samples.size() - ok.size()},
            {"method",
             "Latin hypercube over each assumption's range (uniform); intervals are the samples' 5/50/95 % points; "
             "ranking by standardized regression coefficients where the linear fit explains at least 0.7 of the "
             "variance (linear_r2), else by first-order variance indices of the same samples (binned, bias-corrected)"},
            {"assumptions", assumptions},
            {"fixed", fixed},
            {"figures", figures}};
}

std::map<std::string, std::vector<double>> figure_samples(const UncertaintyPlan& plan, const ReportsByHash& reports) {
    std::map<std::string, std::vector<double>> out;
    for (const auto& f : uncertainty_figures())
        for (const auto& p : plan.samples)
            if (const auto v = figure_of(reports, p, f)) out[f].push_back(*v);
    return out;
}

const std::string& against_folder() {
    static const std::string f = "against";
    return f;
}

nlohmann::json comparison_json(const UncertaintyPlan& a, const ReportsByHash& a_reports, const UncertaintyPlan& b,
                               const ReportsByHash& b_reports) {
    nlohmann::json shared = nlohmann::json::array();
    for (const auto& x : a.sampled)
        for (const auto& y : b.sampled)
            if (x.key == y.key) shared.push_back({{"key", x.key}, {"same_range", x.low == y.low && x.high == y.high}});
    nlohmann::json figures = nlohmann::json::object();
    std::size_t pairs = 0;
    for (const auto& f : uncertainty_figures()) {
        std::vector<double> ratio;
        std::size_t below = 0;
        for (std::size_t i = 0; i < a.samples.size() && i < b.samples.size(); ++i) {
            const auto x = figure_of(a_reports, a.samples[i], f), y = figure_of(b_reports, b.samples[i], f);
            if (!x || !y) continue;
            below += *x < *y ? 1 : 0;
            if (*y != 0) ratio.push_back(*x / *y);
        }
        pairs = std::max(pairs, ratio.size());
        nlohmann::json j = {{"nominal_ratio", nlohmann::json()}};
        const auto nx = figure_of(a_reports, a.nominal, f), ny = figure_of(b_reports, b.nominal, f);
        if (nx && ny && *ny != 0) j["nominal_ratio"] = *nx / *ny;
        if (!ratio.empty())
            j.update({{"p_below", double(below) / double(ratio.size())},
                      {"ratio_p5", quantile(ratio, 0.05)},
                      {"ratio_p50", quantile(ratio, 0.5)},
                      {"ratio_p95", quantile(ratio, 0.95)}});
        figures[f] = j;
    }
    return {{"scenario", b.scenario}, {"pairs", pairs}, {"shared", shared}, {"figures", figures}};
}

std::string uncertainty_markdown(const nlohmann::json& study) {
    std::string md = "# Uncertainty of " + study.at("scenario").get<std::string>() + "\n\n" +
                     std::to_string(study.at("samples").get<std::size_t>()) + " Latin hypercube samples (seed " +
                     std::to_string(study.at("seed").get<std::uint64_t>()) + ", " +
                     std::to_string(study.at("samples_failed").get<std::size_t>()) +
                     " failed) over the assumptions' ranges below. The share of a figure's variance an assumption "
                     "explains is SRC² (standardized regression coefficient) where the linear fit's r² is at least "
                     "0.7, else its first-order index Var(E[figure | assumption]) / Var(figure): `ranked by` says "
                     "which, and the noise floor: the largest share given to one of 8 dummy columns no run saw. Shares "
                     "at or below it (or below 1 %) are left out, and so are assumptions whose range's ends, the rest "
                     "at "
                     "their values, leave the figure as it is.\n\n"
                     "| figure | nominal | 5 % | median | 95 % | paper | r² | ranked by | largest drivers (share of "
                     "variance, or the figure at the range's ends) |\n"
                     "|---|---|---|---|---|---|---|---|---|\n";
    const auto shown = [](const nlohmann::json& v) {
        return v.is_number() ? number(v.get<double>()) : std::string("-");
    };
    for (const auto& f : study_figures(study)) {
        const nlohmann::json& j = study.at("figures").at(f);
        std::string drivers;
        if (j.value("zero_width", false)) drivers = "none: no assumption moves it";
        int n = 0;
        const double floor = std::max(0.01, j.value("noise_floor", 0.0));
        for (const auto& r : j.value("ranked", nlohmann::json::array())) {
            const nlohmann::json& share = r.at("variance_share");
            if (n++ == 3 || (share.is_number() && share.get<double>() <= floor)) break;
            const std::string how = share.is_number()
                                        ? std::to_string(int(std::lround(100 * share.get<double>()))) + " %"
                                        : shown(r.at("at_low")) + " .. " + shown(r.at("at_high"));
            drivers += (drivers.empty() ? "" : ", ") + r.at("key").get<std::string>() + " (" + how + ")" +
                       (r.value("moves_it_alone", true) ? "" : " †");
        }
        const std::string paper = j.contains("paper") ? number(j["paper"]["value"].get<double>()) + ", " +
                                                            j["paper"]["position"].get<std::string>()
                                                      : "-";
        md += "| " + f + " | " + shown(j.at("nominal")) + " | " + shown(j.value("p5", nlohmann::json())) + " | " +
              shown(j.value("p50", nlohmann::json())) + " | " + shown(j.value("p95", nlohmann::json())) + " | " +
              paper + " | " + shown(j.value("linear_r2", nlohmann::json())) + " | " + ranked_by(j) +
              (j.contains("noise_floor")
                   ? " (noise " + std::to_string(int(std::lround(100 * j["noise_floor"].get<double>()))) + " %)"
                   : "") +
              " | " + drivers + " |\n";
    }
    md += "\n## Which measurement to make next\n\n";
    md +=
        "The two assumptions with the largest shares of each figure's variance, of those whose range's ends "
        "move it: measuring them (and fixing them at the measured value: `orbvp calibrate`) narrows its "
        "interval most.\n\n";
    for (const char* f : {"latency_ms", "energy_per_frame_mj"}) {
        const nlohmann::json& fig = study.at("figures").at(f);
        std::vector<nlohmann::json> ranked;
        for (const auto& r : fig.value("ranked", nlohmann::json::array()))
            if (r.value("moves_it_alone", true)) ranked.push_back(r);
        // a figure that varies with nothing ranked: too few samples and no tornado (a sweep's point)
        const bool unranked = !fig.value("zero_width", true) && fig.value("ranked", nlohmann::json::array()).empty();
        std::string keys;
        for (std::size_t i = 0; i < ranked.size() && i < 2; ++i)
            keys +=
                (i ? " and " : "") + std::string("`") + ranked[i].at("key").get<std::string>() + "`" +
                (ranked[i].at("variance_share").is_number()
                     ? " (" + std::to_string(int(std::lround(100 * ranked[i]["variance_share"].get<double>()))) + " %)"
                     : "");
        md += std::string("- ") + f + ", 5-95 % width " +
              (fig.contains("p5") ? number(fig["p95"].get<double>() - fig["p5"].get<double>()) : "-") + ": " +
              (!keys.empty() ? keys
               : unranked    ? "not ranked (" + fig.value("ranking", std::string("-")) + ")"
                             : std::string("nothing: no assumption moves it")) +
              "\n";
    }
    if (study.contains("against")) {
        const nlohmann::json& c = study["against"];
        std::string shared;
        for (const auto& k : c.at("shared"))
            shared += (shared.empty() ? "" : ", ") + std::string("`") + k.at("key").get<std::string>() + "`" +
                      (k.at("same_range").get<bool>() ? "" : " (its draws, on different ranges)");
        md += "\n## Against " + c.at("scenario").get<std::string>() + "\n\n" +
              std::to_string(c.at("pairs").get<std::size_t>()) +
              " pairs of samples, one of each study with the same draws of the assumptions both sample (" +
              (shared.empty() ? std::string("none") : shared) + "); the other study is under `" + against_folder() +
              "/`.\n\n| figure | nominal ratio | P(this < other) | ratio 5 % | median | 95 % |\n"
              "|---|---|---|---|---|---|\n";
        for (const auto& f : uncertainty_figures()) {
            const nlohmann::json& j = c.at("figures").at(f);
            md += "| " + f + " | " + shown(j.at("nominal_ratio")) + " | " +
                  shown(j.value("p_below", nlohmann::json())) + " | " + shown(j.value("ratio_p5", nlohmann::json())) +
                  " | " + shown(j.value("ratio_p50", nlohmann::json())) + " | " +
                  shown(j.value("ratio_p95", nlohmann::json())) + " |\n";
        }
    }
    md += "\n## The assumptions\n\n| key | nominal | low | high | why | range from |\n|---|---|---|---|---|---|\n";
    for (const auto& a : study.at("assumptions"))
        md += "| `" + a.at("key").get<std::string>() + "` | " + a.at("nominal").get<std::string>() + " | " +
              number(a.at("low").get<double>()) + " | " + number(a.at("high").get<double>()) + " | " +
              a.at("why").get<std::string>() + " | " + a.at("range_from").get<std::string>() + " |\n";
    for (const auto& a : study.at("fixed"))
        md += "| `" + a.at("key").get<std::string>() + "` | " + a.at("value").get<std::string>() +
              " | (not sampled) | | " + a.at("why").get<std::string>() + " | |\n";
    return md;
}

void write_study_tables(const std::string& dir, const nlohmann::json& study,
                        const std::vector<std::pair<std::string, std::string>>& extra) {
    std::vector<std::pair<std::string, std::string>> files{{"uncertainty.json", study.dump(2) + "\n"},
                                                           {"uncertainty.md", uncertainty_markdown(study)}};
    files.insert(files.end(), extra.begin(), extra.end());
    for (const auto& [name, text] : files) {
        AtomicFiles f({{(std::filesystem::path(dir) / name).string(), rewritten_by_sweep}}, {});
        write_text_file(f.staging(0), text);
        f.commit();
    }
}

}  // namespace orbvp
