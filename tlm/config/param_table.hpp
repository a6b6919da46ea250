// A configuration struct's parameters, one line each: key, member, default, range, unit and why.
// The parameter set's declarations, the struct's defaults, reading it back from a parameter set
// and the key an error names are all derived from that line, so a key is written once.
#pragma once
#include <any>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tlm/config/param_set.hpp"

namespace orbvp {

template <class T>
class ParamTable {
public:
    template <class M>
    ParamTable& integer(const char* key, M T::*member, long long def, long long min, long long max, const char* unit,
                        const char* doc) {
        return add(spec(key, ParamSet::Kind::Int, std::to_string(def), min, max, unit, doc), member,
                   [member](T& t, const std::string& v) { t.*member = M(std::stoll(v)); });
    }
    template <class M>
    ParamTable& real(const char* key, M T::*member, double def, double min, double max, const char* unit,
                     const char* doc) {
        return add(spec(key, ParamSet::Kind::Real, format_real(def), min, max, unit, doc), member,
                   [member](T& t, const std::string& v) { t.*member = M(std::stod(v)); });
    }
    // The first option is the default.
    template <class M>
    ParamTable& choice(const char* key, M T::*member, std::vector<std::pair<const char*, M>> options, const char* doc) {
        ParamSet::Spec s = spec(key, ParamSet::Kind::Choice, options.front().first, 0, 0, "", doc);
        for (const auto& o : options) s.choices.push_back(o.first);
        return add(std::move(s), member, [member, options](T& t, const std::string& v) {
            for (const auto& o : options)
                if (v == o.first) t.*member = o.second;
        });
    }
    ParamTable& text(const char* key, std::string T::*member, const char* def, const char* doc) {
        return add(spec(key, ParamSet::Kind::Text, def, 0, 0, "", doc), member,
                   [member](T& t, const std::string& v) { t.*member = v; });
    }
    // A text naming a file: relative to the scenario or parameter file that sets it.
    ParamTable& file(const char* key, std::string T::*member, const char* def, const char* doc) {
        text(key, member, def, doc);
        lines_.back().spec.names_file = true;
        return *this;
    }
    // The plausible range of the line before (an assumed value's): low .. high and why, its
    // source or "assumption: ...". Checked against the line's limits and default.
    ParamTable& range(double low, double high, const char* why) {
        ParamSet::Spec& s = lines_.back().spec;
        const double v = std::stod(s.value);
        if ((s.kind != ParamSet::Kind::Int && s.kind != ParamSet::Kind::Real) || !(s.min <= low && low <= v) ||
            !(v <= high && high <= s.max))
            throw std::logic_error("a range outside its parameter's limits or default: " + s.key);
        s.ranged = true;
        s.low = low;
        s.high = high;
        s.range_why = why;
        return *this;
    }
    // The lines of a member struct's own table, in place.
    template <class S>
    ParamTable& nest(S T::*member, const ParamTable<S>& table) {
        for (const auto& l : table.lines_)
            lines_.push_back(
                {l.spec, l.member, [member, assign = l.assign](T& t, const std::string& v) { assign(t.*member, v); }});
        return *this;
    }

    void declare(ParamSet& p) const {
        for (const auto& l : lines_) p.declare(l.spec);
    }
    void read(const ParamSet& p, T& t) const {
        for (const auto& l : lines_) l.assign(t, p.spec(l.spec.key).value);
    }
    void set_defaults(T& t) const {
        for (const auto& l : lines_) l.assign(t, l.spec.value);
    }
    // The key a member of T is declared under (for an error that names it).
    template <class M>
    const std::string& key(M T::*member) const {
        for (const auto& l : lines_)
            if (const auto* m = std::any_cast<M T::*>(&l.member); m && *m == member) return l.spec.key;
        throw std::logic_error("a member without a parameter");
    }

private:
    template <class>
    friend class ParamTable;
    struct Line {
        ParamSet::Spec spec;                                 // with the default as its value
        std::any member;                                     // M T::*, for key()
        std::function<void(T&, const std::string&)> assign;  // from the canonical text
    };
    static ParamSet::Spec spec(const char* key, ParamSet::Kind kind, std::string def, double min, double max,
                               const char* unit, const char* doc) {
        ParamSet::Spec s;
        s.key = key;
        s.kind = kind;
        s.doc = doc;
        s.min = min;
        s.max = max;
        s.value = std::move(def);
        s.unit = unit;
        return s;
    }
    template <class M>
    ParamTable& add(ParamSet::Spec s, M T::*member, std::function<void(T&, const std::string&)> assign) {
        lines_.push_back({std::move(s), member, std::move(assign)});
        return *this;
    }
    std::vector<Line> lines_;
};

// The key of a member of a struct that has a parameter table (`static const ParamTable<T>& params()`).
template <class T, class M>
const std::string& key_of(M T::*member) {
    return T::params().key(member);
}

}  // namespace orbvp
