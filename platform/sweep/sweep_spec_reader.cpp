#include <cmath>
#include <filesystem>
#include <utility>
#include <yaml-cpp/yaml.h>

#include "platform/config/yaml_file.hpp"
#include "platform/report/report_figures.hpp"
#include "platform/sweep/spec_values.hpp"
#include "platform/sweep/sweep_spec.hpp"
#include "tlm/config/closest_names.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

std::string at(const std::string& path, const YAML::Node& n) { return path + ":" + std::to_string(n.Mark().line + 1); }

void check_key(const ParamSet& p, const std::string& key, const std::string& where) {
    if (!p.has(key)) {
        try {
            p.spec(key);
        } catch (const ParamError& e) {
            throw ParamError(where + ": " + e.what());
        }
    }
}

// Reads a sweep spec file a top-level key at a time; every value is set into the declared
// parameters once, so it is checked against its parameter's range where it is written.
class SpecReader {
public:
    explicit SpecReader(const std::string& path)
        : path_(path), dir_(fs::path(path).parent_path()), params_(declared_parameters()) {
        s_.path = path;
    }
    SweepSpec read();

private:
    void scenario(const YAML::Node& v, const std::string& where);
    void set(const YAML::Node& v, const std::string& where);
    void grid(const YAML::Node& v, const std::string& where);
    std::vector<std::string> grid_range(const std::string& k, const YAML::Node& g, const std::string& gw);
    void random(const YAML::Node& v, const std::string& where);
    void random_ranges(const YAML::Node& r, const std::string& rw);
    void objectives(const YAML::Node& v, const std::string& where);
    void find(const YAML::Node& v, const std::string& where);
    void outputs(const YAML::Node& v, const std::string& where);
    void slurm(const YAML::Node& v, const std::string& where);
    void uncertainty(const YAML::Node& v, const std::string& where);
    // The points named so far, checked as each axis and the samples are read: the values kept
    // until a spec is refused stay under twice the cap.
    void check_points() const;
    void finish();

    const std::string path_;
    const fs::path dir_;
    ParamSet params_;
    SweepSpec s_;
    std::string grid_at_, random_at_, uncertainty_at_;
    bool have_random_ = false;
};

SweepSpec SpecReader::read() {
    const YAML::Node root = load_yaml_file(path_, "sweep spec file");
    if (!root.IsMap()) throw ParamError(path_ + ": expected a mapping with 'scenario' and 'grid', 'random' or 'find'");
    for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        const std::string where = at(path_, kv.first);
        if (key == "scenario") scenario(kv.second, where);
        else if (key == "set") set(kv.second, where);
        else if (key == "grid") grid(kv.second, where);
        else if (key == "random") random(kv.second, where);
        else if (key == "objectives") objectives(kv.second, where);
        else if (key == "find") find(kv.second, where);
        else if (key == "outputs") outputs(kv.second, where);
        else if (key == "slurm") slurm(kv.second, where);
        else if (key == "uncertainty") uncertainty(kv.second, where);
        else
            throw ParamError(where + ": unknown key '" + key + "'" +
                             did_you_mean(key, {"scenario", "set", "grid", "random", "objectives", "find", "outputs",
                                                "slurm", "uncertainty"}) +
                             " (expected scenario, set, grid, random, objectives, find, outputs, slurm, uncertainty)");
    }
    finish();
    return std::move(s_);
}

void SpecReader::scenario(const YAML::Node& v, const std::string& where) {
    if (!v.IsScalar()) throw ParamError(where + ": scenario: expected a path_");
    s_.scenario = (dir_ / v.as<std::string>()).lexically_normal().string();
    if (const std::string why = input_file_problem(s_.scenario, "file"); !why.empty())
        throw ParamError(where + ": scenario: '" + s_.scenario + "': " + why);
}

void SpecReader::set(const YAML::Node& v, const std::string& where) {
    if (!v.IsMap()) throw ParamError(where + ": set: expected a mapping of key: value");
    for (const auto& p : v) {
        const std::string k = p.first.as<std::string>();
        check_key(params_, k, at(path_, p.first) + ": set");
        if (!p.second.IsScalar()) throw ParamError(at(path_, p.first) + ": set." + k + ": expected a single value");
        params_.set(k, p.second.Scalar(), at(path_, p.second) + ": set." + k);
        s_.fixed.emplace_back(k, p.second.as<std::string>());
    }
}

void SpecReader::grid(const YAML::Node& v, const std::string& where) {
    if (!v.IsMap() || v.size() == 0) throw ParamError(where + ": grid: expected a mapping of parameter: values");
    grid_at_ = where;
    for (const auto& g : v) {
        const std::string k = g.first.as<std::string>();
        const std::string gw = at(path_, g.first);
        check_key(params_, k, gw + ": grid");
        std::vector<std::string> values;
        if (g.second.IsSequence()) {
            for (const auto& x : g.second) {
                if (!x.IsScalar()) throw ParamError(at(path_, x) + ": grid." + k + ": expected single values");
                params_.set(k, x.Scalar(), at(path_, x) + ": grid." + k);
                values.push_back(x.as<std::string>());
            }
        } else if (g.second.IsMap()) {
            values = grid_range(k, g.second, gw);
        } else {
            throw ParamError(gw + ": grid." + k + ": expected a list of values or {from, to, step}");
        }
        if (values.empty()) throw ParamError(gw + ": grid." + k + ": empty list of values");
        s_.grid.emplace_back(k, std::move(values));
        check_points();
    }
}

std::vector<std::string> SpecReader::grid_range(const std::string& k, const YAML::Node& g, const std::string& gw) {
    double from = NAN, to = NAN, step = NAN;
    for (const auto& f : g) {
        const std::string fk = f.first.as<std::string>();
        if (fk == "from") from = yaml_number(path_, f.second, "grid." + k + ".from");
        else if (fk == "to") to = yaml_number(path_, f.second, "grid." + k + ".to");
        else if (fk == "step") step = yaml_number(path_, f.second, "grid." + k + ".step");
        else
            throw ParamError(at(path_, f.first) + ": unknown key 'grid." + k + "." + fk +
                             "' (expected from, to, step)");
    }
    if (std::isnan(from) || std::isnan(to) || std::isnan(step))
        throw ParamError(gw + ": grid." + k + ": expected from, to and step");
    if (step <= 0) throw ParamError(gw + ": grid." + k + ".step: expected a positive number");
    if (from > to)
        throw ParamError(gw + ": grid." + k + ": bounds reversed (from " + format_number(from) + " > to " +
                         format_number(to) + ")");
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > double(kMaxSweepPoints))
        throw ParamError(gw + ": grid." + k + ": " + format_number(count) + " values; a sweep runs at most " +
                         std::to_string(kMaxSweepPoints) + " points");
    std::vector<std::string> values;
    for (long i = 0; i < long(count); ++i) values.push_back(format_number(from + double(i) * step));
    params_.set(k, values.front(), gw + ": grid." + k + ".from");
    params_.set(k, values.back(), gw + ": grid." + k + ".to");
    return values;
}

void SpecReader::random(const YAML::Node& v, const std::string& where) {
    if (!v.IsMap()) throw ParamError(where + ": random: expected {samples, seed, ranges}");
    have_random_ = true;
    random_at_ = where;
    bool have_samples = false;
    for (const auto& r : v) {
        const std::string rk = r.first.as<std::string>();
        const std::string rw = at(path_, r.first);
        if (rk == "samples" || rk == "seed") {
            const double x = yaml_number(path_, r.second, "random." + rk);
            if (x < (rk == "samples" ? 1 : 0) || x != std::floor(x) || x > 1e9)
                throw ParamError(rw + ": random." + rk + ": expected a " +
                                 (rk == "samples" ? "positive" : "non-negative") + " integer");
            if (rk == "samples" && x > double(kMaxSweepPoints))
                throw ParamError(rw + ": random.samples: " + format_number(x) + " samples; a sweep runs at most " +
                                 std::to_string(kMaxSweepPoints) + " points");
            if (rk == "samples") {
                s_.samples = int(x);
                have_samples = true;
            } else {
                s_.seed = std::uint64_t(x);
            }
        } else if (rk == "ranges") {
            random_ranges(r.second, rw);
        } else {
            throw ParamError(rw + ": unknown key 'random." + rk + "' (expected samples, seed, ranges)");
        }
    }
    if (!have_samples || s_.ranges.empty()) throw ParamError(where + ": random: expected samples and ranges");
    check_points();
}

void SpecReader::random_ranges(const YAML::Node& r, const std::string& rw) {
    if (!r.IsMap() || r.size() == 0)
        throw ParamError(rw + ": random.ranges: expected a mapping of parameter: [low, high]");
    for (const auto& g : r) {
        const std::string k = g.first.as<std::string>();
        const std::string gw = at(path_, g.first);
        check_key(params_, k, gw + ": random.ranges");
        const auto kind = params_.spec(k).kind;
        if (kind != ParamSet::Kind::Int && kind != ParamSet::Kind::Real)
            throw ParamError(gw + ": random.ranges." + k + ": not a numeric parameter");
        if (!g.second.IsSequence() || g.second.size() != 2)
            throw ParamError(gw + ": random.ranges." + k + ": expected [low, high]");
        const double lo = yaml_number(path_, g.second[0], "random.ranges." + k);
        const double hi = yaml_number(path_, g.second[1], "random.ranges." + k);
        if (lo > hi)
            throw ParamError(gw + ": random.ranges." + k + ": bounds reversed (" + format_number(lo) + " > " +
                             format_number(hi) + ")");
        if (lo < params_.spec(k).min || hi > params_.spec(k).max)
            throw ParamError(gw + ": random.ranges." + k + ": [" + format_number(lo) + ", " + format_number(hi) +
                             "] outside the parameter's range [" + format_number(params_.spec(k).min) + ", " +
                             format_number(params_.spec(k).max) + "]");
        s_.ranges.emplace_back(k, std::make_pair(lo, hi));
    }
}

void SpecReader::objectives(const YAML::Node& v, const std::string& where) {
    if (!v.IsSequence() || v.size() == 0) throw ParamError(where + ": objectives: expected a list of figures");
    for (const auto& o : v) {
        const std::string f = yaml_text(path_, o, "objectives");
        if (const std::string why = report_figure_problem(f); !why.empty())
            throw ParamError(at(path_, o) + ": objectives: " + why);
        s_.objectives.push_back(f);
    }
}

void SpecReader::outputs(const YAML::Node& v, const std::string& where) {
    std::vector<std::string> words;
    if (v.IsSequence())
        for (const auto& w : v) words.push_back(yaml_text(path_, w, "outputs"));
    else words.push_back(yaml_text(path_, v, "outputs"));
    s_.outputs = OutputSet::parse(words, where + ": outputs");
}

void SpecReader::find(const YAML::Node& v, const std::string& where) {
    if (!v.IsMap()) throw ParamError(where + ": find: expected {parameter, min, max, tolerance, require}");
    std::string parameter, require;
    double lo = NAN, hi = NAN, tol = NAN;
    YAML::Node require_node;
    for (const auto& f : v) {
        const std::string fk = f.first.as<std::string>();
        if (fk == "parameter") {
            parameter = yaml_text(path_, f.second, "find.parameter");
            check_key(params_, parameter, at(path_, f.second) + ": find.parameter");
            const auto kind = params_.spec(parameter).kind;
            if (kind != ParamSet::Kind::Int && kind != ParamSet::Kind::Real)
                throw ParamError(at(path_, f.second) + ": find.parameter: '" + parameter + "' is not numeric");
        } else if (fk == "min") lo = yaml_number(path_, f.second, "find.min");
        else if (fk == "max") hi = yaml_number(path_, f.second, "find.max");
        else if (fk == "tolerance") tol = yaml_number(path_, f.second, "find.tolerance");
        else if (fk == "require") {
            require = yaml_text(path_, f.second, "find.require");
            require_node = f.second;
        } else
            throw ParamError(at(path_, f.first) + ": unknown key 'find." + fk +
                             "' (expected parameter, min, max, tolerance, require)");
    }
    if (parameter.empty() || std::isnan(lo) || std::isnan(hi) || std::isnan(tol) || !require_node)
        throw ParamError(where + ": find: expected parameter, min, max, tolerance and require");
    if (lo >= hi)
        throw ParamError(where + ": find: bounds reversed (min " + format_number(lo) + " >= max " + format_number(hi) +
                         ")");
    if (tol <= 0) throw ParamError(where + ": find.tolerance: expected a positive number");
    try {
        s_.find = FindSpec{parameter,
                           lo,
                           hi,
                           tol,
                           params_.spec(parameter).kind == ParamSet::Kind::Int,
                           RequireExpr(require, report_figure_problem)};
    } catch (const std::invalid_argument& e) {
        throw ParamError(at(path_, require_node) + ": find." + e.what());
    }
    if (s_.find->integer) s_.find->tolerance = std::max(1.0, std::round(tol));
}

void SpecReader::slurm(const YAML::Node& v, const std::string& where) {
    if (!v.IsMap())
        throw ParamError(where + ": slurm: expected {partition, account, time, cpus_per_task, sbatch_args}");
    SlurmOptions& o = s_.slurm;
    for (const auto& f : v) {
        const std::string fk = f.first.as<std::string>();
        const std::string fw = at(path_, f.second);
        std::string why;
        if (fk == "partition" || fk == "account" || fk == "time") {
            const std::string value = yaml_text(path_, f.second, "slurm." + fk);
            why = slurm_option_problem(fk, value);
            (fk == "partition" ? o.partition : fk == "account" ? o.account : o.time) = value;
        } else if (fk == "cpus_per_task") {
            const double n = yaml_number(path_, f.second, "slurm.cpus_per_task");
            if (n < 1 || n > 1024 || n != std::floor(n)) why = "cpus_per_task: expected an integer from 1 to 1024";
            else o.cpus_per_task = int(n);
        } else if (fk == "sbatch_args") {
            if (!f.second.IsSequence()) why = "sbatch_args: expected a list of sbatch options";
            for (std::size_t i = 0; why.empty() && f.second.IsSequence() && i < f.second.size(); ++i) {
                o.sbatch_args.push_back(yaml_text(path_, f.second[i], "slurm.sbatch_args"));
                why = slurm_option_problem("sbatch_args", o.sbatch_args.back());
            }
        } else {
            throw ParamError(at(path_, f.first) + ": unknown key 'slurm." + fk + "'" +
                             did_you_mean(fk, {"partition", "account", "time", "cpus_per_task", "sbatch_args"}) +
                             " (expected partition, account, time, cpus_per_task, sbatch_args)");
        }
        if (!why.empty()) throw ParamError(fw + ": slurm." + why);
    }
}

void SpecReader::uncertainty(const YAML::Node& v, const std::string& where) {
    if (!v.IsMap()) throw ParamError(where + ": uncertainty: expected {samples, seed}");
    uncertainty_at_ = where;
    bool have_samples = false;
    for (const auto& u : v) {
        const std::string uk = u.first.as<std::string>();
        const std::string uw = at(path_, u.first);
        if (uk != "samples" && uk != "seed")
            throw ParamError(uw + ": unknown key 'uncertainty." + uk + "' (expected samples, seed)");
        const double x = yaml_number(path_, u.second, "uncertainty." + uk);
        const double least = uk == "samples" ? kMinUncertaintySamples : 0;
        if (x < least || x != std::floor(x) || x > 1e9)
            throw ParamError(uw + ": uncertainty." + uk + ": expected " +
                             (uk == "samples" ? "an integer of at least " + std::to_string(kMinUncertaintySamples)
                                              : std::string("a non-negative integer")) +
                             ", not " + format_number(x));
        if (uk == "samples") {
            s_.uncertainty.samples = int(x);
            have_samples = true;
        } else {
            s_.uncertainty.seed = std::uint64_t(x);
        }
    }
    if (!have_samples) throw ParamError(where + ": uncertainty: expected samples");
}

void SpecReader::check_points() const {
    double points = std::max(1, s_.samples);
    std::string factors = s_.samples > 0 ? std::to_string(s_.samples) + " samples" : "";
    for (const auto& [k, values] : s_.grid) {
        points *= double(values.size());
        factors += (factors.empty() ? "" : " x ") + std::to_string(values.size()) + " " + k;
    }
    if (points > double(kMaxSweepPoints))
        throw ParamError((grid_at_.empty() ? random_at_ : grid_at_) + ": " + format_number(points) + " points (" +
                         factors + "); a sweep runs at most " + std::to_string(kMaxSweepPoints));
}

void SpecReader::finish() {
    if (s_.scenario.empty()) throw ParamError(path_ + ": no 'scenario'");
    if (s_.find && (!s_.grid.empty() || have_random_))
        throw ParamError(path_ + ": find: cannot be combined with grid or random");
    if (s_.find && !uncertainty_at_.empty())
        throw ParamError(uncertainty_at_ +
                         ": uncertainty: a find: spec bisects on each point's figures, not on intervals; "
                         "study the answer with orbvp uncertainty --set instead");
    if (!s_.find && s_.grid.empty() && !have_random_) throw ParamError(path_ + ": expected 'grid', 'random' or 'find'");
    for (const auto& k : s_.varied_keys())
        for (const auto& [fk, fv] : s_.fixed)
            if (k == fk) throw ParamError(path_ + ": '" + k + "' is both fixed (set) and varied");
    if (s_.objectives.empty()) s_.objectives = {"latency_ms", "energy_per_frame_mj", "aluts"};
    if (s_.find) {  // both ends must be values the parameter accepts
        s_.point({{s_.find->parameter, format_number(s_.find->min)}});
        s_.point({{s_.find->parameter, format_number(s_.find->max)}});
    }
}

}  // namespace

SweepSpec load_sweep_spec(const std::string& path) { return SpecReader(path).read(); }

}  // namespace orbvp
