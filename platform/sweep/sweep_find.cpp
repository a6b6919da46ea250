#include "platform/sweep/sweep_find.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

namespace orbvp {
namespace {

std::string text(double v, bool integer) {
    char b[40];
    if (integer) std::snprintf(b, sizeof b, "%lld", static_cast<long long>(std::llround(v)));
    else std::snprintf(b, sizeof b, "%.12g", v);
    return b;
}

double value_of(const PointRecord& r) { return std::strtod(r.point.values.at(0).second.c_str(), nullptr); }

// Over the points in parameter order: each named figure moves one way only, and `require`
// switches from failing to holding once. Returns what breaks it, or "".
// A point that completed no frame fails `require` and has no figures to compare.
std::string monotone_violation(const FindSpec& f, const std::vector<PointRecord>& all) {
    std::vector<const PointRecord*> rs;
    for (const auto& r : all)
        if (r.completed()) rs.push_back(&r);
    for (const auto& name : f.require.names()) {
        int direction = 0;
        for (std::size_t i = 1; i < rs.size(); ++i) {
            const double a = rs[i - 1]->figures.at(name), b = rs[i]->figures.at(name);
            const double d = b - a;
            if (std::abs(d) <= 1e-9 * std::max(std::abs(a), std::abs(b))) continue;
            const int s = d > 0 ? 1 : -1;
            if (direction != 0 && s != direction) {
                char b2[256];
                std::snprintf(b2, sizeof b2, "%s %s, then %s from %.6g at %s to %.6g at %s", name.c_str(),
                              direction > 0 ? "rises" : "falls", s > 0 ? "rises" : "falls", a,
                              rs[i - 1]->point.values[0].second.c_str(), b, rs[i]->point.values[0].second.c_str());
                return b2;
            }
            direction = s;
        }
    }
    bool held = false;
    for (const auto& r : all) {
        const bool h = r.completed() && f.require.holds(r.figures);
        if (held && !h)
            return "require holds below " + f.parameter + " = " + r.point.values[0].second + " and fails there";
        held = held || h;
    }
    return "";
}

}  // namespace

FindOutcome run_find(const SweepSpec& spec, SweepBackend& backend, unsigned probes_per_round) {
    const FindSpec& f = *spec.find;
    std::map<double, PointRecord> seen;  // by value
    FindOutcome out;
    auto snap = [&](double v) { return std::strtod(text(v, f.integer).c_str(), nullptr); };  // as results.csv shows it
    auto evaluate = [&](const std::vector<double>& values) {
        std::vector<SweepPoint> pts;
        for (double v : values)
            if (!seen.count(v)) pts.push_back(spec.point({{f.parameter, text(v, f.integer)}}));
        for (auto& r : backend.evaluate(pts)) seen.emplace(value_of(r), std::move(r));
    };
    auto failed = [&]() -> const PointRecord* {
        for (const auto& [v, r] : seen)
            if (!r.result.ok) return &r;
        return nullptr;
    };
    auto holds = [&](double v) { return seen.at(v).completed() && f.require.holds(seen.at(v).figures); };

    double lo = snap(f.min), hi = snap(f.max);
    evaluate({lo, hi});
    nlohmann::json answer = {{"parameter", f.parameter},
                             {"require", f.require.text()},
                             {"min", f.min},
                             {"max", f.max},
                             {"tolerance", f.tolerance},
                             {"value", nullptr}};
    std::string why;
    const PointRecord* bad = failed();
    if (bad) {
        why = "the run at " + f.parameter + " = " + bad->point.values[0].second + " failed: " + bad->result.error;
    } else if (holds(lo)) {
        answer["value"] = lo;
        answer["bracket"] = {lo, lo};
    } else if (!holds(hi)) {
        why = "no value in [" + text(lo, f.integer) + ", " + text(hi, f.integer) + "] meets the requirement";
    } else {
        // lo fails, hi holds: shrink the bracket with `probes` evenly spaced points per round.
        const unsigned probes = std::max(1u, probes_per_round);
        while (hi - lo > f.tolerance && !failed()) {
            std::vector<double> vs;
            for (unsigned i = 1; i <= probes; ++i) {
                const double v = snap(lo + (hi - lo) * double(i) / double(probes + 1));
                if (v > lo && v < hi && (vs.empty() || v != vs.back())) vs.push_back(v);
            }
            if (vs.empty()) break;
            evaluate(vs);
            if (failed()) break;
            double new_lo = lo, new_hi = hi;
            for (double v : vs)
                if (holds(v)) {
                    new_hi = v;
                    break;
                } else {
                    new_lo = v;
                }
            lo = new_lo;
            hi = new_hi;
        }
        if ((bad = failed())) {
            why = "the run at " + f.parameter + " = " + bad->point.values[0].second + " failed: " + bad->result.error;
        } else {
            answer["value"] = hi;
            answer["bracket"] = {lo, hi};
        }
    }
    for (auto& [v, r] : seen) out.records.push_back(std::move(r));
    answer["evaluations"] = out.records.size();
    const std::string violation = failed() || !why.empty() ? "" : monotone_violation(f, out.records);
    answer["monotone"] = violation.empty();
    if (!violation.empty()) {
        why = "not monotone in " + f.parameter + ": " + violation + "; bisection cannot answer this question";
        answer["value"] = nullptr;
    }
    if (!why.empty()) answer["reason"] = why;
    if (answer["value"].is_number() && f.integer) answer["value"] = std::llround(answer["value"].get<double>());
    out.answered = !answer["value"].is_null();
    out.answer = answer;
    return out;
}

}  // namespace orbvp
