#include "tlm/config/param_set.hpp"

#include "tlm/config/closest_names.hpp"

#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace orbvp {
namespace {

// Decimal, or hexadecimal with an explicit 0x: "020" is twenty, never octal 16 as strtoll's base
// detection would read it.
bool parse_int(const std::string& text, long long& out) {
    const std::size_t digits = text.find_first_not_of("+-") == 1 ? 1 : 0;
    if (text.size() <= digits || !std::isdigit((unsigned char)text[digits])) return false;
    const bool hex = text.compare(digits, 2, "0x") == 0 || text.compare(digits, 2, "0X") == 0;
    char* end = nullptr;
    errno = 0;
    out = std::strtoll(text.c_str(), &end, hex ? 16 : 10);
    return errno == 0 && *end == '\0';
}

bool parse_real(const std::string& text, double& out) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    out = std::strtod(text.c_str(), &end);
    return errno == 0 && *end == '\0' && std::isfinite(out);
}

ParamError error(const std::string& origin, const std::string& key, const std::string& value,
                 const std::string& expected) {
    return ParamError(origin + ": parameter '" + printable(key) + "' = '" + printable(value) + "': expected " +
                      expected);
}

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
    return s;
}

}  // namespace

std::string format_real(double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

std::string printable(const std::string& text) {
    std::string out;
    for (const unsigned char c : text) {
        if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c < 0x20 || c == 0x7f) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        } else out += char(c);
    }
    return out;
}

void ParamSet::declare(Spec s) {
    if (lookup(s.key)) throw std::logic_error("parameter declared twice: " + s.key);
    specs_.push_back(std::move(s));
}

const ParamSet::Spec* ParamSet::lookup(const std::string& key) const {
    for (const auto& s : specs_)
        if (s.key == key) return &s;
    return nullptr;
}

ParamError ParamSet::invalid(const std::string& key, const std::string& expected) const {
    const Spec& s = spec(key);
    return error(s.origin, key, s.value, expected);
}

bool ParamSet::has(const std::string& key) const { return lookup(key) != nullptr; }

const ParamSet::Spec& ParamSet::spec(const std::string& key) const {
    if (const Spec* s = lookup(key)) return *s;
    std::vector<std::string> keys;
    for (const auto& s : specs_) keys.push_back(s.key);
    throw ParamError("unknown parameter '" + key + "'" + did_you_mean(key, keys) + " (`orbvp params` lists the " +
                     std::to_string(keys.size()) + " keys)");
}

void ParamSet::set(const std::string& key, const std::string& value, const std::string& origin) {
    Spec* s = const_cast<Spec*>(lookup(key));
    if (!s) {
        try {
            spec(key);  // throws, listing the known keys
        } catch (const ParamError& e) {
            throw ParamError(origin + ": " + e.what());
        }
    }
    auto bad = [&](const std::string& expected) { return error(origin, key, value, expected); };
    switch (s->kind) {
    case Kind::Int: {
        long long v;
        std::ostringstream range;
        range << "an integer in [" << (long long)s->min << ", " << (long long)s->max << "]";
        if (!parse_int(value, v) || v < s->min || v > s->max) throw bad(range.str());
        s->value = std::to_string(v);
        break;
    }
    case Kind::Real: {
        double v;
        if (!parse_real(value, v) || v < s->min || v > s->max)
            throw bad("a number in [" + format_real(s->min) + ", " + format_real(s->max) + "]");
        s->value = format_real(v);
        break;
    }
    case Kind::Choice: {
        bool ok = false;
        for (const auto& c : s->choices) ok = ok || c == value;
        if (!ok) throw bad("one of " + join(s->choices, ", "));
        s->value = value;
        break;
    }
    case Kind::Text: s->value = value; break;
    }
    s->origin = origin;
}

void ParamSet::set_range(const std::string& key, double low, double high, const std::string& origin) {
    Spec* s = const_cast<Spec*>(lookup(key));
    if (!s) {
        set(key, "", origin);  // throws, listing the known keys
        return;
    }
    const std::string given = "{" + format_real(low) + ", " + format_real(high) + "}";
    auto bad = [&](const std::string& expected) {
        return ParamError(origin + ": parameter '" + printable(key) + "' range = " + given + ": expected " + expected);
    };
    if (s->kind != Kind::Int && s->kind != Kind::Real) throw bad("no range (only a number has one)");
    if (!std::isfinite(low) || !std::isfinite(high) || low > high || low < s->min || high > s->max)
        throw bad("low <= high, both in [" + format_real(s->min) + ", " + format_real(s->max) + "]");
    if (s->kind == Kind::Int && (low != std::floor(low) || high != std::floor(high))) throw bad("integer ends");
    s->ranged = true;
    s->low = low;
    s->high = high;
    s->range_origin = origin;
}

void ParamSet::set_assignment(const std::string& assignment, const std::string& origin) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw ParamError(origin + ": '" + assignment + "': expected key=value");
    set(assignment.substr(0, eq), assignment.substr(eq + 1), origin);
}

long long ParamSet::get_int(const std::string& key) const {
    const Spec& s = spec(key);
    if (s.kind != Kind::Int) throw std::logic_error("parameter is not an integer: " + key);
    return std::stoll(s.value);
}

double ParamSet::get_real(const std::string& key) const {
    const Spec& s = spec(key);
    if (s.kind == Kind::Real || s.kind == Kind::Int) return std::stod(s.value);
    throw std::logic_error("parameter is not a number: " + key);
}

const std::string& ParamSet::get_text(const std::string& key) const { return spec(key).value; }

nlohmann::json ParamSet::to_json() const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& s : specs_) {
        switch (s.kind) {
        case Kind::Int: j[s.key] = std::stoll(s.value); break;
        case Kind::Real: j[s.key] = std::stod(s.value); break;
        default: j[s.key] = s.value;
        }
    }
    return j;
}

std::string ParamSet::to_markdown() const {
    std::ostringstream os;
    os << "| key | default | range | plausible | unit | what and why |\n|---|---|---|---|---|---|\n";
    for (const auto& s : specs_) {
        std::string range;
        if (s.kind == Kind::Int) range = std::to_string((long long)s.min) + " .. " + std::to_string((long long)s.max);
        if (s.kind == Kind::Real) range = format_real(s.min) + " .. " + format_real(s.max);
        if (s.kind == Kind::Choice) range = join(s.choices, " \\| ");
        if (s.kind == Kind::Text) range = "text";
        const std::string plausible =
            s.ranged ? format_real(s.low) + " .. " + format_real(s.high) + ": " + s.range_why : "";
        os << "| `" << s.key << "` | `" << s.value << "` | " << range << " | " << plausible << " | " << s.unit << " | "
           << s.doc << " |\n";
    }
    return os.str();
}

}  // namespace orbvp
