#include "platform/config/scenario.hpp"

#include "modules/feature_extractor/orb_config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <yaml-cpp/yaml.h>

#include "platform/config/yaml_file.hpp"
#include "platform/host/bundled_data.hpp"
#include "tlm/config/closest_names.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

// A node a --set made has no place in the file: its errors name the --set.
std::string where(const std::string& path, const YAML::Node& n) {
    if (n.Mark().line < 0) return "--set";
    return path + ":" + std::to_string(n.Mark().line + 1);
}

// The file's entry a --set of a scenario key replaces, before the file is read, so it is checked
// as the file's would be.
bool apply_scenario_set(YAML::Node& root, const std::string& assignment) {
    const std::size_t eq = assignment.find('=');
    const std::string key = assignment.substr(0, eq);
    if (eq == std::string::npos ||
        std::find(scenario_keys().begin(), scenario_keys().end(), key) == scenario_keys().end())
        return false;
    const std::string value = assignment.substr(eq + 1);
    if (key.rfind("frames.", 0) != 0) {  // removed first: a new entry has no line, so errors name the --set
        root.remove(key);
        root[key] = value;
        return true;
    }
    const std::string field = key.substr(7);
    YAML::Node frames = root["frames"];
    if (!frames.IsMap()) frames = YAML::Node(YAML::NodeType::Map);
    if (field == "folder" || field == "files") {  // the frames named instead of the file's, and its count
        frames.remove("folder");
        frames.remove("files");
        frames.remove("count");
        if (field == "folder") {
            frames["folder"] = value.empty() ? value : fs::absolute(value).string();
        } else {
            YAML::Node list(YAML::NodeType::Sequence);
            std::size_t at = 0;
            for (std::size_t comma; at <= value.size(); at = comma + 1) {
                comma = std::min(value.find(',', at), value.size());
                const std::string file = value.substr(at, comma - at);
                list.push_back(file.empty() ? file : fs::absolute(file).string());
            }
            frames["files"] = list;
        }
    } else {
        frames.remove(field);
        frames[field] = value;
    }
    root["frames"] = frames;
    return true;
}

std::vector<std::string> folder_frames(const fs::path& dir, const std::string& origin) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw ParamError(origin + ": frames.folder '" + dir.string() + "' is not a folder");
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && (e.path().extension() == ".png" || e.path().extension() == ".jpg" ||
                                    e.path().extension() == ".jpeg" || e.path().extension() == ".pgm"))
            files.insert(e.path().string());
    if (files.empty())
        throw ParamError(origin + ": frames.folder '" + dir.string() + "' holds no .png, .jpg, .jpeg or .pgm file");
    return {files.begin(), files.end()};
}

// A parameter that names a file, set in a scenario or parameter file, is relative to that file's
// folder as frames are (so the scenario works from any folder); from --set, to the current one.
std::string parameter_value(const ParamSet& params, const fs::path& file_dir, const std::string& key,
                            const std::string& value) {
    if (!params.has(key) || !params.spec(key).names_file || value.empty() || fs::path(value).is_absolute())
        return value;
    return (file_dir / value).lexically_normal().string();
}

// A scenario's name names its default OUTDIR (out/NAME): it must stay one folder name there.
void check_name(const std::string& name, const std::string& at) {
    // The default OUTDIR is out/NAME: any name a folder may have, but one folder.
    if (name.empty() || name == "." || name == ".." || name.find_first_of(std::string("/\0", 2)) != std::string::npos)
        throw ParamError(at + ": 'name' = '" + printable(name) +
                         "': expected a plain name (not empty, no '/' or NUL byte, not '.' or '..')");
}

// The file as given or, for a relative path that is not there, the bundled scenario of that name
// ("default", "default.yaml" or "scenarios/default.yaml" from any folder).
std::string scenario_file(const std::string& given) {
    std::error_code ec;
    if (fs::exists(given, ec) || ec) return given;  // reading it says what else is wrong
    fs::path rel = fs::path(given).lexically_normal();
    if (rel.is_relative() && !rel.empty()) {
        if (*rel.begin() == "scenarios") rel = rel.lexically_relative("scenarios");
        if (rel.extension().empty()) rel += ".yaml";
        if (const std::string bundled = data_paths::find(rel.string());
            !bundled.empty() && fs::is_regular_file(bundled, ec))
            return bundled;
    }
    throw ParamError(given + ": no such scenario file");
}

// A count in base 10 ("020" is 20), or 0 for anything else (spaces, a fraction, beyond a long).
long decimal(const std::string& text) {
    long v = 0;
    const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), v, 10);
    return err == std::errc() && end == text.data() + text.size() ? v : 0;
}

long decimal(const YAML::Node& n) { return n.IsScalar() ? decimal(n.Scalar()) : 0; }

bool parse_number(const std::string& text, double& out) {
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return !text.empty() && *end == '\0' && std::isfinite(out);
}

// One `key: value` of a file's parameters, or `key: {value: V, range: {low: L, high: H}}` (either
// field may be left out): the range narrows or widens the key's plausible one.
void set_parameter(ParamSet& params, const std::string& path, const YAML::Node& key, const YAML::Node& value) {
    const std::string k = key.as<std::string>();
    const std::string at = where(path, key);
    const fs::path dir = fs::path(path).parent_path();
    const char* expected = "expected a single value or {value: V, range: {low: L, high: H}}";
    if (value.IsScalar()) return params.set(k, parameter_value(params, dir, k, value.as<std::string>()), at);
    if (!value.IsMap()) throw ParamError(at + ": parameter '" + k + "': " + expected);
    for (const auto& f : value) {
        const std::string fk = f.first.as<std::string>();
        const std::string fat = where(path, f.first);
        if (fk == "value" && f.second.IsScalar()) {
            params.set(k, parameter_value(params, dir, k, f.second.as<std::string>()), fat);
        } else if (fk == "range") {
            double ends[2] = {NAN, NAN};
            int given = 0;
            for (const auto& e : f.second.IsMap() ? f.second : YAML::Node()) {
                const std::string ek = e.first.as<std::string>();
                const int i = ek == "low" ? 0 : ek == "high" ? 1 : -1;
                if (i < 0 || !e.second.IsScalar() || !std::isnan(ends[i]) ||
                    !parse_number(e.second.as<std::string>(), ends[i]))
                    throw ParamError(where(path, e.first) + ": parameter '" + k + "' range." + ek +
                                     ": expected low: NUMBER and high: NUMBER");
                ++given;
            }
            if (given != 2) throw ParamError(fat + ": parameter '" + k + "' range: expected {low: L, high: H}");
            params.set_range(k, ends[0], ends[1], fat);
        } else {
            throw ParamError(fat + ": parameter '" + k + "." + fk + "': " + expected);
        }
    }
}

}  // namespace

const std::vector<std::string>& scenario_keys() {
    static const std::vector<std::string> k{"name",         "description",   "frames.folder", "frames.files",
                                            "frames.count", "frames.repeat", "frames.resize"};
    return k;
}

Scenario load_scenario(const std::string& given, const std::vector<std::string>& sets, void (*declare)(ParamSet&),
                       const std::vector<std::string>& overlays) {
    const std::string path = scenario_file(given);
    Scenario s;
    s.path = path;
    s.name = fs::path(path).stem().string();
    declare(s.params);
    YAML::Node root = load_yaml_file(path, "scenario file");
    if (!root.IsMap()) throw ParamError(path + ": expected a mapping with 'frames' and 'parameters'");
    // Frames named by --set first: they drop the file's count, not a --set's.
    std::vector<std::string> ordered = sets, parameter_sets;
    std::stable_partition(ordered.begin(), ordered.end(), [](const std::string& a) {
        return a.rfind("frames.folder=", 0) == 0 || a.rfind("frames.files=", 0) == 0;
    });
    for (const auto& a : ordered)
        if (!apply_scenario_set(root, a)) parameter_sets.push_back(a);
    const fs::path dir = fs::path(path).parent_path();
    bool have_frames = false, named = false;
    for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        const YAML::Node& v = kv.second;
        const std::string at = where(path, kv.first);
        if (key == "name" || key == "description") {
            if (!v.IsScalar()) throw ParamError(at + ": '" + key + "': expected text");
            if (key == "name") {
                s.name = v.as<std::string>();
                check_name(s.name, at);
                named = true;
            }
        } else if (key == "frames") {
            if (!v.IsMap()) throw ParamError(at + ": 'frames': expected a mapping with 'folder' or 'files'");
            long count = -1, repeat = -1;
            std::string count_at;
            for (const auto& f : v) {
                const std::string fk = f.first.as<std::string>();
                const std::string fat = where(path, f.first);
                if (fk == "folder") {
                    if (!f.second.IsScalar()) throw ParamError(fat + ": 'frames.folder': expected a path");
                    auto found = folder_frames(dir / f.second.as<std::string>(), fat);
                    s.frames.insert(s.frames.end(), found.begin(), found.end());
                } else if (fk == "files") {
                    if (!f.second.IsSequence()) throw ParamError(fat + ": 'frames.files': expected a list of paths");
                    for (const auto& file : f.second) {
                        if (!file.IsScalar())
                            throw ParamError(where(path, file) +
                                             ": 'frames.files': expected a path in each item, not " +
                                             (file.IsSequence() ? "a list"
                                              : file.IsMap()    ? "a mapping"
                                                                : "an empty item"));
                        const fs::path p = dir / file.as<std::string>();
                        if (const std::string why = input_file_problem(p.string(), "file"); !why.empty())
                            throw ParamError(where(path, file) + ": frames.files: '" + p.string() + "': " + why);
                        s.frames.push_back(p.string());
                    }
                } else if (fk == "count") {
                    count = decimal(f.second);
                    if (count < 1) throw ParamError(fat + ": 'frames.count': expected a positive decimal integer");
                    count_at = fat;
                } else if (fk == "repeat") {
                    repeat = decimal(f.second);
                    if (repeat < 1 || repeat > 1000000)
                        throw ParamError(fat + ": 'frames.repeat': expected a positive integer (frames to deliver)");
                } else if (fk == "resize") {
                    const std::string v = f.second.IsScalar() ? f.second.as<std::string>() : "";
                    const std::size_t x = std::min(v.find('x'), v.size());
                    const long w = decimal(v.substr(0, x)), h = x < v.size() ? decimal(v.substr(x + 1)) : 0;
                    if (w < kMinImageSide || h < kMinImageSide || w > kMaxImageSide || h > kMaxImageSide)
                        throw ParamError(fat + ": 'frames.resize': expected WxH, e.g. 1280x720, each side " +
                                         std::to_string(kMinImageSide) + ".." + std::to_string(kMaxImageSide));
                    s.resize_width = int(w);
                    s.resize_height = int(h);
                } else {
                    throw ParamError(fat + ": unknown key 'frames." + fk + "'" +
                                     did_you_mean(fk, {"folder", "files", "count", "repeat", "resize"}) +
                                     " (expected folder, files, count, repeat, resize)");
                }
            }
            if (s.frames.empty()) throw ParamError(at + ": 'frames' names no frame (give folder or files)");
            if (count > long(s.frames.size()))
                throw ParamError(count_at + ": 'frames.count' = " + std::to_string(count) + ": expected at most " +
                                 std::to_string(s.frames.size()) + ", the frames the scenario names");
            if (count > 0) s.frames.resize(std::size_t(count));
            const std::size_t distinct = s.frames.size();
            for (std::size_t i = distinct; repeat > 0 && i < std::size_t(repeat); ++i)
                s.frames.push_back(s.frames[i % distinct]);
            if (repeat > 0) s.frames.resize(std::size_t(repeat));
            have_frames = true;
        } else if (key == "parameters") {
            if (!v.IsMap()) throw ParamError(at + ": 'parameters': expected a mapping of key: value");
            for (const auto& p : v) set_parameter(s.params, path, p.first, p.second);
        } else {
            throw ParamError(at + ": unknown key '" + key + "'" +
                             did_you_mean(key, {"name", "description", "frames", "parameters"}) +
                             " (expected name, description, frames, parameters)");
        }
    }
    if (!have_frames) throw ParamError(path + ": no 'frames' section");
    if (!named) check_name(s.name, path + ": the file name, the scenario's default name,");
    for (const std::string& overlay : overlays) apply_overlay(s.params, overlay);
    for (const auto& a : parameter_sets) s.params.set_assignment(a, "--set " + a);
    return s;
}

void apply_overlay(ParamSet& params, const std::string& path) {
    const YAML::Node root = load_yaml_file(path, "parameter file (--params)");
    if (!root.IsMap()) throw ParamError(path + ": expected a mapping with 'parameters'");
    for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        if (key != "parameters")
            throw ParamError(where(path, kv.first) + ": unknown key '" + key +
                             "' (a parameter file holds 'parameters' only)");
        if (!kv.second.IsMap())
            throw ParamError(where(path, kv.first) + ": 'parameters': expected a mapping of key: value");
        for (const auto& p : kv.second) set_parameter(params, path, p.first, p.second);
    }
}

}  // namespace orbvp
