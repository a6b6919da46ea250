// The platform's parameter set: every assumption is a named, documented, typed parameter with a
// default and a range. The same dotted keys are used in scenario files, `--set key=value` and the
// report, so a run's report says exactly what was in force. Plain C++ (no SystemC), shared by the
// reference model and the platform.
#pragma once
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace orbvp {

// Bad input: what the user gave (a file, a value, an output location) is wrong, and the message
// says where and what was expected. Every command ends on one with exit status 2.
class BadInput : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A configuration error: says which key, from where (file:line, "--set"), and what was expected.
class ParamError : public BadInput {
public:
    using BadInput::BadInput;
};

// `text` as a message quotes it: control bytes written \n, \t or \xNN, so a NUL cannot cut the
// message short nor a newline or an escape sequence forge a line of it.
std::string printable(const std::string& text);

// A real as its canonical text: enough digits to read back the same double.
std::string format_real(double v);

class ParamSet {
public:
    enum class Kind { Int, Real, Choice, Text };

    struct Spec {
        std::string key;
        Kind kind;
        std::string doc;                   // why this default: the reasoning an architect needs
        double min = 0, max = 0;           // Int, Real
        std::vector<std::string> choices;  // Choice
        std::string value;                 // current value, canonical text
        std::string origin = "default";    // where the value came from
        std::string unit;                  // of an Int or Real; empty for a count
        bool names_file = false;           // Text: a path, relative to the file that sets it
        // Int, Real whose value is an assumption: where it plausibly lies (within min..max) and
        // why; what `orbvp uncertainty` samples. A scenario may narrow or widen it.
        bool ranged = false;
        double low = 0, high = 0;
        std::string range_why;
        std::string range_origin = "default";
    };

    // Declares a key with its value as the default (ParamTable declares a struct's keys).
    void declare(Spec s);

    // Sets a declared key from text; throws ParamError naming the key, the origin and what was expected.
    void set(const std::string& key, const std::string& value, const std::string& origin);
    // Sets a declared number's plausible range; throws ParamError naming the key, the origin and
    // what was expected (low <= high, both within the key's limits).
    void set_range(const std::string& key, double low, double high, const std::string& origin);
    // Parses "key=value" as given on the command line.
    void set_assignment(const std::string& assignment, const std::string& origin = "--set");

    // The error for a value that is in range but does not fit the rest of the configuration
    // (e.g. more levels than the hardware has registers for): "origin: parameter 'key' = 'v':
    // expected <expected>", in the same form as set()'s.
    ParamError invalid(const std::string& key, const std::string& expected) const;

    bool has(const std::string& key) const;
    long long get_int(const std::string& key) const;
    double get_real(const std::string& key) const;
    const std::string& get_text(const std::string& key) const;  // Choice or Text
    const Spec& spec(const std::string& key) const;
    const std::vector<Spec>& specs() const { return specs_; }

    // {"key": value, ...} with numbers as numbers: what the report records.
    nlohmann::json to_json() const;
    // Markdown table of every parameter (key, default, limits, plausible range, unit, doc) for
    // docs/parameters.md.
    std::string to_markdown() const;

private:
    const Spec* lookup(const std::string& key) const;
    std::vector<Spec> specs_;
};

}  // namespace orbvp
