// The runs of an uncertainty study of a scenario: its ranged parameters (the assumptions), a
// Latin hypercube of samples over their ranges, the nominal point and, per assumption, a point at
// each end of its range with the rest at their values (the tornado). Every point is checked
// against the scenario's parameters before anything runs.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "platform/sweep/sweep_spec.hpp"

namespace orbvp {

struct Assumption {
    std::string key, unit, why, origin;  // origin: where the range came from
    bool technology = false;             // a technology file's coefficient, not a parameter
    int line = 0;                        // technology: its line in the file
    double low = 0, high = 0;
    std::string nominal;  // the scenario's value, canonical text
    bool integer = false;
};

struct UncertaintyPlan {
    std::string scenario;  // resolved path
    std::uint64_t seed = 0;
    std::vector<std::string> sets;    // --set, as given
    std::vector<Assumption> sampled;  // low < high
    std::vector<Assumption> fixed;    // a zero-width range: not sampled
    SweepSpec spec;                   // the scenario, nothing fixed: makes the points
    SweepPoint nominal;
    std::vector<SweepPoint> samples;
    std::vector<std::vector<double>> values;  // [sample][sampled assumption], as run
    std::vector<SweepPoint> at_low, at_high;  // [sampled assumption], or none (one_at_a_time off)
    // The technology file variants the points name (power.technology), path -> text: written
    // into OUTDIR/tech/ before anything runs, each named by its contents' hash.
    std::map<std::string, std::string> technology_files;

    // Every point once (the tornado's ends may repeat the nominal), for the runners.
    std::vector<SweepPoint> distinct_points() const;
};

// Throws ParamError (file:line, key, what was expected) for a scenario or range it refuses.
// `outdir` is where the technology variants will lie (their paths are in the points). `sets`
// ("key=value", as --set) hold in every point, and a ranged key among them is fixed, not sampled
// (a measured or calibrated value). Without `one_at_a_time` the plan has no tornado (at_low and
// at_high empty): the intervals only, as a sweep's point studies take them.
UncertaintyPlan plan_uncertainty(const std::string& scenario, std::size_t samples, std::uint64_t seed,
                                 const std::string& outdir, const std::vector<std::string>& sets = {},
                                 bool one_at_a_time = true);

// Writes the plan's technology file variants (technology_files), each whole or not at all.
void write_technology_files(const UncertaintyPlan& plan);

}  // namespace orbvp
