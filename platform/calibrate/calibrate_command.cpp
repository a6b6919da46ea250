// `orbvp calibrate SPEC.yaml -o OUTDIR [-j N]`: fits the spec's parameters to its measured
// figures, each evaluation point one `orbvp run` process per measurement (SystemC elaborates
// once per process). Writes OUTDIR/calibration.json and OUTDIR/calibrated.yaml (a parameter
// file for `orbvp run --params`), all or nothing; says plainly when the data cannot determine
// the fit.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "platform/calibrate/calibrate_command.hpp"
#include "platform/calibrate/calibration_fit.hpp"
#include "platform/calibrate/calibration_spec.hpp"
#include "platform/host/input_error.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/run/point_runner.hpp"
#include "tlm/config/param_set.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

std::string text(double v, bool integer) {
    char b[40];
    if (integer) std::snprintf(b, sizeof b, "%lld", (long long)std::llround(v));
    else std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

// A figure of a report: a summary key or a dotted path from the top ("resources.total.aluts").
const nlohmann::json* figure(const nlohmann::json& report, const std::string& key) {
    const nlohmann::json* node = &report["summary"];
    if (key.rfind("resources.", 0) == 0) {
        node = &report;
        for (std::size_t a = 0, b; a != std::string::npos; a = b == std::string::npos ? b : b + 1) {
            const std::string part = key.substr(a, (b = key.find('.', a)) - a);
            if (!node->is_object() || !node->contains(part)) return nullptr;
            node = &(*node)[part];
        }
        return node->is_number() ? node : nullptr;
    }
    return node->contains(key) && (*node)[key].is_number() ? &(*node)[key] : nullptr;
}

// Runs every (parameter vector, measurement) as an orbvp run, -j at a time, memoised by the
// exact --set list (the Jacobian revisits its base point).
class Evaluator {
public:
    Evaluator(const CalibrationSpec& s, std::string runs, unsigned jobs)
        : spec_(s), runs_(std::move(runs)), jobs_(jobs) {}

    std::vector<std::string> sets(const Eigen::VectorXd& p, const Measurement& m) const {
        std::vector<std::string> out = m.sets;
        for (std::size_t i = 0; i < spec_.fit.size(); ++i)
            out.push_back(spec_.fit[i].key + "=" + text(p[Eigen::Index(i)], spec_.fit[i].integer));
        return out;
    }

    // The reports of each measurement at each parameter vector: [vector][measurement].
    std::vector<std::vector<nlohmann::json>> reports(const std::vector<Eigen::VectorXd>& batch) {
        struct Job {
            std::string key;
            std::vector<std::string> sets;
        };
        std::vector<Job> todo;
        std::vector<std::vector<std::string>> keys(batch.size());
        for (std::size_t b = 0; b < batch.size(); ++b)
            for (const Measurement& m : spec_.measurements) {
                Job j{"", sets(batch[b], m)};
                for (const auto& s : j.sets) j.key += s + "\n";
                keys[b].push_back(j.key);
                if (!cache_.count(j.key) &&
                    std::none_of(todo.begin(), todo.end(), [&](const Job& t) { return t.key == j.key; }))
                    todo.push_back(j);
            }
        std::atomic<std::size_t> next{0};
        std::mutex lock;
        auto worker = [&] {
            for (std::size_t i; (i = next++) < todo.size();) {
                const std::string dir = runs_ + "/run" + std::to_string(counter_++);
                PointResult r = run_point({spec_.scenario, todo[i].sets, dir, "",
                                           point_run_args(OutputSet::report_only(), runs_ + "/frame-cache")});
                std::error_code ec;
                fs::remove_all(dir, ec);  // our own scratch run: only its report matters
                fs::remove(dir + ".log", ec);
                if (!r.ok)
                    throw std::runtime_error("a calibration point failed (" + spec_.scenario + " with " + todo[i].key +
                                             "): " + r.error);
                std::lock_guard<std::mutex> g(lock);
                cache_[todo[i].key] = std::move(r.report);
            }
        };
        std::vector<std::thread> pool;
        std::vector<std::exception_ptr> errors(jobs_);
        for (unsigned t = 0; t < jobs_; ++t)
            pool.emplace_back([&, t] {
                try {
                    worker();
                } catch (...) {
                    errors[t] = std::current_exception();
                    next = todo.size();
                }
            });
        for (auto& t : pool) t.join();
        for (auto& e : errors)
            if (e) std::rethrow_exception(e);
        std::vector<std::vector<nlohmann::json>> out(batch.size());
        for (std::size_t b = 0; b < batch.size(); ++b)
            for (const auto& k : keys[b]) out[b].push_back(cache_.at(k));
        return out;
    }

    std::size_t runs() const { return counter_; }

private:
    const CalibrationSpec& spec_;
    std::string runs_;
    unsigned jobs_;
    std::atomic<std::size_t> counter_{0};
    std::map<std::string, nlohmann::json> cache_;
};

std::string spec_at(const CalibrationSpec& s, int line, const std::string& key) {
    return s.path + ":" + std::to_string(line) + ": " + key;
}

}  // namespace

int run_calibrate(const CalibrateOptions& o) {
    try {
        const CalibrationSpec spec = load_calibration_spec(o.spec);  // every spec error before anything runs
        AtomicOutput out(o.outdir, "orbvp calibrate", "calibration.json");
        const unsigned jobs = o.jobs > 0 ? unsigned(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
        fs::create_directories(out.staging() + "/runs");
        Evaluator ev(spec, out.staging() + "/runs", jobs);
        int figures = 0;  // the fitted ones; checks are only compared
        for (const auto& m : spec.measurements)
            for (const auto& f : m.figures) figures += f.check ? 0 : 1;
        if (figures == 0) throw ParamError(spec.path + ": every measured figure is a check: nothing to fit");

        std::vector<FitBound> bounds;
        for (const auto& f : spec.fit) bounds.push_back({f.key, f.min, f.max, f.start, f.integer});
        // The first point checks that every measured figure is in the reports.
        Eigen::VectorXd start(bounds.size());
        for (std::size_t i = 0; i < bounds.size(); ++i) start[Eigen::Index(i)] = bounds[i].start;
        const auto first = ev.reports({start}).front();
        for (std::size_t k = 0; k < spec.measurements.size(); ++k)
            for (const auto& fig : spec.measurements[k].figures)
                if (!figure(first[k], fig.key))
                    throw ParamError(spec_at(spec, fig.line, fig.key) + ": no report has this figure (report.json of " +
                                     spec.scenario + ")");

        const BatchEvaluator residuals = [&](const std::vector<Eigen::VectorXd>& batch) {
            const auto reps = ev.reports(batch);
            std::vector<Eigen::VectorXd> r;
            for (const auto& rep : reps) {
                Eigen::VectorXd v(figures);
                int i = 0;
                for (std::size_t k = 0; k < spec.measurements.size(); ++k)
                    for (const auto& fig : spec.measurements[k].figures)  // relative: each figure on its own scale
                        if (!fig.check)
                            v[i++] = (figure(rep[k], fig.key)->get<double>() - fig.value) / std::abs(fig.value);
                r.push_back(v);
            }
            return r;
        };
        const FitOutcome fit = fit_bounded(bounds, figures, residuals, spec.max_condition);
        const auto final_reports = ev.reports({fit.parameters}).front();

        nlohmann::json fitted = nlohmann::json::object(), measurements = nlohmann::json::array(),
                       directions = nlohmann::json::array();
        for (std::size_t i = 0; i < bounds.size(); ++i) {
            const double v = fit.parameters[Eigen::Index(i)];
            fitted[bounds[i].key] = bounds[i].integer ? nlohmann::json(std::llround(v)) : nlohmann::json(v);
        }
        double worst = 0;
        for (std::size_t k = 0; k < spec.measurements.size(); ++k) {
            nlohmann::json m = {{"name", spec.measurements[k].name},
                                {"set", spec.measurements[k].sets},
                                {"figures", nlohmann::json::array()}};
            for (const auto& fig : spec.measurements[k].figures) {
                const double pred = figure(final_reports[k], fig.key)->get<double>();
                const double rel = (pred - fig.value) / std::abs(fig.value);
                m["figures"].push_back({{"key", fig.key},
                                        {"measured", fig.value},
                                        {"predicted", pred},
                                        {"relative_residual", rel},
                                        {"fitted", !fig.check}});
                if (!fig.check) worst = std::max(worst, std::abs(rel));
            }
            measurements.push_back(m);
        }
        std::vector<std::string> undetermined;
        for (const auto& d : fit.directions) {
            nlohmann::json p = nlohmann::json::object();
            for (const auto& [key, w] : d.parameters) {
                p[key] = w;
                if (std::find(undetermined.begin(), undetermined.end(), key) == undetermined.end())
                    undetermined.push_back(key);
            }
            directions.push_back({{"singular_value", d.singular_value}, {"parameters", p}});
        }
        const nlohmann::json result = {
            {"spec", spec.path},
            {"scenario", spec.scenario},
            {"fitted", fitted},
            {"identifiable", fit.identifiable},
            {"why_not_identifiable", fit.identifiable ? nlohmann::json(nullptr) : nlohmann::json(fit.why)},
            {"condition_number",
             std::isfinite(fit.condition_number) ? nlohmann::json(fit.condition_number) : nlohmann::json(nullptr)},
            {"max_condition", spec.max_condition},
            {"unidentifiable_directions", directions},
            {"measurements", measurements},
            {"worst_relative_residual", worst},
            {"bounds",
             [&] {
                 nlohmann::json b = nlohmann::json::object();
                 for (const auto& f : spec.fit)
                     b[f.key] = {{"min", f.min}, {"max", f.max}, {"start", f.start}, {"integer", f.integer}};
                 return b;
             }()},
            {"runs", ev.runs()},
            {"levenberg_marquardt_status", fit.lm_status}};
        // The parameter file carries only what the data determined.
        std::string yaml = "# orbvp calibrate " + spec.path + ": " +
                           (fit.identifiable ? "identifiable" : "NOT identifiable: " + fit.why) +
                           "\n# worst relative residual " + text(worst, false) + "\nparameters:\n";
        for (std::size_t k = 0; k < bounds.size(); ++k) {
            const bool determined =
                std::find(undetermined.begin(), undetermined.end(), bounds[k].key) == undetermined.end();
            yaml += std::string(determined ? "  " : "  # undetermined: ") + bounds[k].key + ": " +
                    text(fit.parameters[Eigen::Index(k)], bounds[k].integer) + "\n";
        }
        fs::remove_all(out.staging() + "/runs");
        write_text_file(out.staging() + "/calibration.json", result.dump(2) + "\n");
        write_text_file(out.staging() + "/calibrated.yaml", yaml);
        out.commit();
        if (fit.identifiable) {
            std::printf("calibrate: fitted %s; worst relative residual %.3g; condition number %.3g; %zu runs -> %s\n",
                        fitted.dump().c_str(), worst, fit.condition_number, ev.runs(), out.target().c_str());
        } else {
            std::printf("calibrate: NOT IDENTIFIABLE: %s.\n", fit.why.c_str());
            for (const auto& d : directions)
                std::printf("  undetermined together: %s\n", d["parameters"].dump().c_str());
            std::printf(
                "  the values in calibration.json are one of many that fit as well; calibrated.yaml keeps only the "
                "determined ones -> %s\n",
                out.target().c_str());
        }
        return 0;
    } catch (...) {
        return command_failed("orbvp calibrate");
    }
}

}  // namespace orbvp
