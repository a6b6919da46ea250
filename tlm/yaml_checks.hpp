// The one way orbvp reads a YAML input file (scenario, parameter file, sweep and calibration
// specs, technology file). Before yaml-cpp builds its tree, one pass over the parser's events
// refuses what yaml-cpp accepts but an orbvp input may not have: an alias or anchor (a few
// hundred bytes of aliases expand to billions of nodes), nesting deeper than any orbvp file
// needs (yaml-cpp recurses once a level), a mapping of more keys than any orbvp file needs, a
// key given twice in one mapping (yaml-cpp keeps both, and lookups see only the first), a key
// that is not plain text (`? [a, b]`, which later fails as a "bad conversion" with no file or
// key) and a second document.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <yaml-cpp/yaml.h>

namespace orbvp {

// The largest YAML input file read: 40 times the largest bundled one (frames.files can list
// 3000 frames; a longer sequence is a frames.folder), parsed in a tenth of a second.
constexpr std::uintmax_t kMaxYamlBytes = 256u << 10;
// Keys of one mapping: orbvp's largest, `parameters`, has under 100. yaml-cpp builds a large
// mapping in quadratic time (100 000 keys: 2 s).
constexpr std::size_t kMaxYamlKeys = 1000;
// Mappings and lists inside each other: the deepest orbvp file has 4.
constexpr int kMaxYamlDepth = 32;

// The tree of YAML `text` read from `file`, or a FileError "file:line: 'key': what".
YAML::Node parse_yaml(const std::string& text, const std::string& file);

// parse_yaml of the file `path`, read as read_input_file does (`what` names the kind of file).
YAML::Node load_yaml_file(const std::string& path, const std::string& what);

// 1-based line of a node, 0 when yaml-cpp has no position for it.
inline int yaml_line(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

}  // namespace orbvp
