// A JSON Schema (draft 2020-12) validator for the subset docs/report.schema.json uses, so the
// tests check the schema without a new dependency: type, const, enum, minimum, required,
// properties, additionalProperties, items and "#/$defs/NAME" references. A schema using any
// other keyword is refused (it would pass unchecked); annotations ($schema, $id, title,
// description) are skipped. Besides what is invalid, it lists what the schema does not describe:
// a key matched by neither properties nor an additionalProperties schema.
#pragma once
#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace orbvp::test {

class SchemaSubset {
public:
    explicit SchemaSubset(nlohmann::json schema) : root_(std::move(schema)) { check_keywords(root_, "#"); }

    std::vector<std::string> errors;       // "/summary/latency_ms: expected number, got \"x\""
    std::vector<std::string> undescribed;  // "/summary/new_key"

    bool validate(const nlohmann::json& doc) {
        errors.clear();
        undescribed.clear();
        check(root_, doc, "");
        return errors.empty();
    }

private:
    nlohmann::json root_;

    void check_keywords(const nlohmann::json& s, const std::string& where) {
        static const std::set<std::string> known = {
            "$schema", "$id",      "title",      "description",          "$defs", "$ref", "type", "const", "enum",
            "minimum", "required", "properties", "additionalProperties", "items"};
        if (s.is_boolean()) return;
        if (!s.is_object()) throw std::invalid_argument(where + ": a schema is an object or a boolean");
        for (const auto& [k, v] : s.items()) {
            if (!known.count(k))
                throw std::invalid_argument(where + ": keyword '" + k + "' is outside the checked subset");
            if (k == "$defs" || k == "properties")
                for (const auto& [name, sub] : v.items()) check_keywords(sub, where + "/" + k + "/" + name);
            else if (k == "additionalProperties" || k == "items") check_keywords(v, where + "/" + k);
        }
    }

    const nlohmann::json& resolve(const std::string& ref) const {
        const std::string prefix = "#/$defs/";
        if (ref.rfind(prefix, 0) != 0 || !root_["$defs"].contains(ref.substr(prefix.size())))
            throw std::invalid_argument("$ref " + ref + ": not a definition of the schema");
        return root_["$defs"][ref.substr(prefix.size())];
    }

    static bool has_type(const nlohmann::json& v, const std::string& t) {
        if (t == "object") return v.is_object();
        if (t == "array") return v.is_array();
        if (t == "string") return v.is_string();
        if (t == "boolean") return v.is_boolean();
        if (t == "null") return v.is_null();
        if (t == "number") return v.is_number();
        if (t == "integer")
            return v.is_number_integer() ||
                   (v.is_number_float() && v.get<double>() == double((long long)v.get<double>()));
        throw std::invalid_argument("type '" + t + "' is not a JSON Schema type");
    }

    void check(const nlohmann::json& s, const nlohmann::json& v, const std::string& at) {
        if (s.is_boolean()) {
            if (!s.get<bool>()) errors.push_back(at + ": not allowed here");
            return;
        }
        if (s.contains("$ref")) check(resolve(s["$ref"]), v, at);
        if (s.contains("type")) {
            const nlohmann::json types = s["type"].is_array() ? s["type"] : nlohmann::json::array({s["type"]});
            bool ok = false;
            for (const auto& t : types) ok |= has_type(v, t.get<std::string>());
            if (!ok) {
                errors.push_back(at + ": expected " + s["type"].dump() + ", got " + v.dump().substr(0, 60));
                return;
            }
        }
        if (s.contains("const") && v != s["const"])
            errors.push_back(at + ": expected " + s["const"].dump() + ", got " + v.dump());
        if (s.contains("enum") && std::find(s["enum"].begin(), s["enum"].end(), v) == s["enum"].end())
            errors.push_back(at + ": " + v.dump() + " is not one of " + s["enum"].dump());
        if (s.contains("minimum") && v.is_number() && v.get<double>() < s["minimum"].get<double>())
            errors.push_back(at + ": " + v.dump() + " is below the minimum " + s["minimum"].dump());
        if (v.is_object()) check_object(s, v, at);
        if (v.is_array() && s.contains("items"))
            for (std::size_t i = 0; i < v.size(); ++i) check(s["items"], v[i], at + "/" + std::to_string(i));
    }

    void check_object(const nlohmann::json& s, const nlohmann::json& v, const std::string& at) {
        if (s.contains("required"))
            for (const auto& k : s["required"])
                if (!v.contains(k.get<std::string>())) errors.push_back(at + "/" + k.get<std::string>() + ": missing");
        const bool described = s.contains("properties") || s.contains("additionalProperties");
        for (const auto& [k, sub] : v.items()) {
            if (s.contains("properties") && s["properties"].contains(k)) check(s["properties"][k], sub, at + "/" + k);
            else if (s.contains("additionalProperties") && !s["additionalProperties"].is_boolean())
                check(s["additionalProperties"], sub, at + "/" + k);
            else if (s.contains("additionalProperties")) {
                if (!s["additionalProperties"].get<bool>())
                    errors.push_back(at + "/" + k + ": not a key of the schema");
                else undescribed.push_back(at + "/" + k);
            } else if (described || !s.contains("$ref")) undescribed.push_back(at + "/" + k);
        }
    }
};

}  // namespace orbvp::test
