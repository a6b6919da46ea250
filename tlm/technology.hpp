// The technology file: coefficients of the device, its memories and DSPs, the DDR, the I/O and
// the processor cores, and nothing about any block (blocks declare their own structure and
// activity, modules/<block>/<block>_cost.*). Every coefficient carries its provenance:
//
//   technology: "Stratix V 5SGXA7 (28 nm)"
//   logic:                                 # a group
//     aluts_per_adder_bit: {value: 1, source: "Stratix V handbook: arithmetic mode, ..."}
//     toggle_rate: {value: 0.125, assumption: "EPE's default toggle rate"}
//   m20k:
//     widths: {value: [40, 20, 10, 5, 2, 1], source: "..."}
//
// Keys are "group.name". Each entry has a `value` (a number in the key's range, or a list of
// them where the schema says so) and exactly one of `source` (where it comes from) or
// `assumption` (why it is what it is); an assumed scalar also gives its plausible range,
// `range: {low: L, high: H}`, around its value. Every key of the schema (technology.cpp) must be present and no other: a
// malformed file throws TechnologyFileError naming the file, the line and the key.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace orbvp {

class TechnologyFileError : public std::runtime_error {
public:
    TechnologyFileError(const std::string& file, int line, const std::string& key, const std::string& what);
};

class Technology {
public:
    struct Coefficient {
        std::vector<double> values;  // one for a scalar
        std::string provenance;      // the source, or the assumption's reasoning
        bool assumption = false;
        // An assumed scalar's plausible range (`range: {low: L, high: H}` beside its value).
        bool ranged = false;
        double low = 0, high = 0;
        int line = 0;  // of the file, for messages
    };

    static Technology load(const std::string& path);
    static Technology parse(const std::string& yaml_text, const std::string& source);

    double operator()(const std::string& key) const;                // a scalar coefficient
    const std::vector<double>& list(const std::string& key) const;  // a list coefficient
    const std::string& name() const { return name_; }
    const std::string& file() const { return file_; }
    const std::map<std::string, Coefficient>& coefficients() const { return coefficients_; }
    // {key: {value, source | assumption}} for the report.
    nlohmann::json to_json() const;

private:
    const Coefficient& at(const std::string& key) const;
    std::string name_, file_;
    std::map<std::string, Coefficient> coefficients_;
};

}  // namespace orbvp
