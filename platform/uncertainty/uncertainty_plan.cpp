#include "platform/uncertainty/uncertainty_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include <filesystem>
#include <regex>
#include <sstream>

#include "platform/config/scenario.hpp"
#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/power/power_model.hpp"
#include "tlm/config/input_file.hpp"
#include "tlm/technology.hpp"
#include "platform/soc/soc_config.hpp"
#include "platform/sweep/spec_values.hpp"
#include "platform/uncertainty/latin_hypercube.hpp"

namespace orbvp {
namespace {

// An end of the assumption's range as a point passes it.
std::string end_value(const Assumption& a, double v) {
    return a.integer ? std::to_string(std::llround(v)) : format_number(v);
}

// The scenario's technology file with some coefficients replaced on their lines: the entry's
// `value: V` is the first on its line, as the bundled file's flow form has it.
class TechnologyVariants {
public:
    TechnologyVariants(std::string path, std::string outdir) : path_(std::move(path)), outdir_(std::move(outdir)) {
        std::istringstream in(read_input_file(path_, "technology file", 1 << 20));
        for (std::string l; std::getline(in, l);) lines_.push_back(l);
    }
    // The path of the variant with `values`, its text added to `files`.
    std::string variant(const std::vector<std::pair<const Assumption*, std::string>>& values,
                        std::map<std::string, std::string>& files) const {
        std::vector<std::string> lines = lines_;
        static const std::regex value(R"(value:\s*[^,}\s]+)");
        for (const auto& [a, v] : values) {
            std::string& l = lines.at(std::size_t(a->line - 1));
            if (!std::regex_search(l, value))
                throw ParamError(path_ + ":" + std::to_string(a->line) + ": " + a->key +
                                 ": expected {value: V, ...} on one line (orbvp uncertainty replaces V)");
            l = std::regex_replace(l, value, "value: " + v, std::regex_constants::format_first_only);
        }
        std::string text;
        for (const auto& l : lines) text += l + "\n";
        const std::string file =
            (std::filesystem::absolute(outdir_) / "tech" / (fnv1a(text) + ".yaml")).lexically_normal().string();
        files.emplace(file, text);
        return file;
    }

private:
    std::string path_, outdir_;
    std::vector<std::string> lines_;
};

}  // namespace

std::vector<SweepPoint> UncertaintyPlan::distinct_points() const {
    std::vector<SweepPoint> all{nominal};
    all.insert(all.end(), samples.begin(), samples.end());
    all.insert(all.end(), at_low.begin(), at_low.end());
    all.insert(all.end(), at_high.begin(), at_high.end());
    std::set<std::string> seen;
    std::vector<SweepPoint> out;
    for (auto& p : all)
        if (seen.insert(p.hash).second) out.push_back(p);
    return out;
}

UncertaintyPlan plan_uncertainty(const std::string& scenario, std::size_t samples, std::uint64_t seed,
                                 const std::string& outdir, const std::vector<std::string>& sets, bool one_at_a_time) {
    const Scenario sc = load_scenario(scenario, sets, &SocConfig::declare);
    UncertaintyPlan plan;
    plan.scenario = sc.path;
    plan.seed = seed;
    plan.sets = sets;
    for (const auto& s : sc.params.specs()) {
        if (!s.ranged) continue;
        Assumption a{s.key, s.unit, s.range_why, s.range_origin, false,
                     0,     s.low,  s.high,      s.value,        s.kind == ParamSet::Kind::Int};
        // a value given with --set is known (measured, fitted): it is not sampled
        const bool set = s.origin.rfind("--set", 0) == 0;
        if (set) a.why = "fixed by " + s.origin + " (its range: " + a.why + ")";
        (a.low < a.high && !set ? plan.sampled : plan.fixed).push_back(std::move(a));
    }
    // The technology file's ranged coefficients after the parameters.
    const std::string& tech_key = key_of(&SocConfig::power_technology);
    const std::string tech_file = technology_path(sc.params.get_text(tech_key));
    try {
        const Technology technology = Technology::load(tech_file);
        for (const auto& [key, c] : technology.coefficients()) {
            if (!c.ranged) continue;
            const std::string origin = "technology file " + std::filesystem::path(tech_file).filename().string();
            Assumption a{key,  "", c.provenance, origin, true, c.line, c.low, c.high, format_number(c.values.at(0)),
                         false};
            (a.low < a.high ? plan.sampled : plan.fixed).push_back(std::move(a));
        }
    } catch (const TechnologyFileError& e) {
        throw ParamError(sc.params.spec(tech_key).origin + ": " + tech_key + ": " + e.what());
    }
    const TechnologyVariants variants(tech_file, outdir);
    // The point for a value of each assumption given (the rest at their values).
    const auto point = [&](const std::vector<std::pair<std::size_t, std::string>>& given) {
        std::vector<std::pair<std::string, std::string>> params;
        std::vector<std::pair<const Assumption*, std::string>> tech;
        for (const auto& [j, v] : given) {
            if (plan.sampled[j].technology) tech.emplace_back(&plan.sampled[j], v);
            else params.emplace_back(plan.sampled[j].key, v);
        }
        if (!tech.empty()) params.emplace_back(tech_key, variants.variant(tech, plan.technology_files));
        return plan.spec.point(params);
    };
    plan.spec.path = sc.path;
    plan.spec.scenario = sc.path;
    for (const auto& set : sets) {
        const auto eq = set.find('=');
        plan.spec.fixed.emplace_back(set.substr(0, eq), set.substr(eq + 1));  // load_scenario checked the form
    }
    plan.nominal = plan.spec.point({});
    std::vector<std::string> names;
    for (const auto& a : plan.sampled) names.push_back(a.key);
    const auto unit = latin_hypercube(samples, names, seed);
    for (const auto& u : unit) {
        std::vector<std::pair<std::size_t, std::string>> v;
        std::vector<double> x;
        for (std::size_t j = 0; j < plan.sampled.size(); ++j) {
            v.emplace_back(j, value_in_range(plan.sampled[j].low, plan.sampled[j].high, plan.sampled[j].integer, u[j]));
            x.push_back(std::strtod(v.back().second.c_str(), nullptr));
        }
        plan.samples.push_back(point(v));
        plan.values.push_back(std::move(x));
    }
    for (std::size_t j = 0; one_at_a_time && j < plan.sampled.size(); ++j) {
        plan.at_low.push_back(point({{j, end_value(plan.sampled[j], plan.sampled[j].low)}}));
        plan.at_high.push_back(point({{j, end_value(plan.sampled[j], plan.sampled[j].high)}}));
    }
    return plan;
}

void write_technology_files(const UncertaintyPlan& plan) {
    for (const auto& [file, text] : plan.technology_files) {
        std::filesystem::create_directories(std::filesystem::path(file).parent_path());
        AtomicFiles f({{file, rewritten_by_sweep}}, {});
        write_text_file(f.staging(0), text);
        f.commit();
    }
}

}  // namespace orbvp
