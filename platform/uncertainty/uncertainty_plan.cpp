#include "platform/uncertainty/uncertainty_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "platform/config/scenario.hpp"
#include "platform/soc/soc_config.hpp"
#include "platform/uncertainty/latin_hypercube.hpp"

namespace orbvp {
namespace {

// A value at `u` (0..1) of the assumption's range: integers take each whole value of the range
// with equal odds; reals at 12 significant digits, as a sweep passes them.
std::string value_at(const Assumption& a, double u) {
    if (a.integer) {
        const long long lo = std::llround(a.low), hi = std::llround(a.high);
        return std::to_string(lo + std::min<long long>(hi - lo, (long long)(u * double(hi - lo + 1))));
    }
    char b[40];
    std::snprintf(b, sizeof b, "%.12g", a.low + u * (a.high - a.low));
    return b;
}

std::string end_value(const Assumption& a, double v) {
    char b[40];
    std::snprintf(b, sizeof b, a.integer ? "%.0f" : "%.12g", v);
    return b;
}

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

UncertaintyPlan plan_uncertainty(const std::string& scenario, std::size_t samples, std::uint64_t seed) {
    const Scenario sc = load_scenario(scenario, {}, &SocConfig::declare);
    UncertaintyPlan plan;
    plan.scenario = sc.path;
    plan.seed = seed;
    for (const auto& s : sc.params.specs()) {
        if (!s.ranged) continue;
        Assumption a{s.key, s.unit, s.range_why, s.range_origin, s.low, s.high, s.value, s.kind == ParamSet::Kind::Int};
        (a.low < a.high ? plan.sampled : plan.fixed).push_back(std::move(a));
    }
    plan.spec.path = sc.path;
    plan.spec.scenario = sc.path;
    plan.nominal = plan.spec.point({});
    const auto unit = latin_hypercube(samples, plan.sampled.size(), seed);
    for (const auto& u : unit) {
        std::vector<std::pair<std::string, std::string>> v;
        for (std::size_t j = 0; j < plan.sampled.size(); ++j)
            v.emplace_back(plan.sampled[j].key, value_at(plan.sampled[j], u[j]));
        plan.samples.push_back(plan.spec.point(v));
        std::vector<double> x;
        for (const auto& [k, text] : plan.samples.back().values) x.push_back(std::strtod(text.c_str(), nullptr));
        plan.values.push_back(std::move(x));
    }
    for (const auto& a : plan.sampled) {
        plan.at_low.push_back(plan.spec.point({{a.key, end_value(a, a.low)}}));
        plan.at_high.push_back(plan.spec.point({{a.key, end_value(a, a.high)}}));
    }
    return plan;
}

}  // namespace orbvp
