#include "tlm/yaml_checks.hpp"

#include <map>
#include <sstream>
#include <vector>
#include <yaml-cpp/eventhandler.h>

#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace {

// Throws at the first event orbvp refuses; the key path names where ("parameters.fast.threshold").
class Checker : public YAML::EventHandler {
public:
    explicit Checker(const std::string& file) : file_(file) {}

    void OnDocumentStart(const YAML::Mark& m) override {
        if (++documents_ > 1) fail(m, "", "a second YAML document ('---'): a file holds one");
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override { value(m, anchor); }
    void OnAlias(const YAML::Mark& m, YAML::anchor_t) override {
        fail(m, path(), "a YAML alias (*name): aliases and anchors are not accepted, write the value out");
    }
    void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, const std::string& text) override {
        if (!at_key()) return value(m, anchor);
        no_anchor(m, anchor);
        Level& l = levels_.back();
        const auto [it, fresh] = l.seen.emplace(text, m.line + 1);
        if (!fresh) fail(m, path(text), "given twice (first at line " + std::to_string(it->second) + ")");
        if (l.seen.size() > kMaxYamlKeys)
            fail(m, path(), "more than " + std::to_string(kMaxYamlKeys) + " keys in one mapping");
        l.key = text;
        l.want_key = false;
    }
    void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(m, anchor, false);
    }
    void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        open(m, anchor, true);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapEnd() override { close(); }

private:
    struct Level {
        bool map = false;
        bool want_key = true;             // a map's next scalar is a key
        std::string key;                  // a map's current key
        std::map<std::string, int> seen;  // key -> line
    };

    [[noreturn]] void fail(const YAML::Mark& m, const std::string& key, const std::string& what) const {
        throw FileError(file_, m.is_null() ? 0 : m.line + 1, key, what);
    }
    std::string path(const std::string& last = "") const {
        std::string p;
        for (const Level& l : levels_)
            if (l.map && !l.want_key) p += (p.empty() ? "" : ".") + l.key;
        if (!last.empty()) p += (p.empty() ? "" : ".") + last;
        return p;
    }
    bool at_key() const { return !levels_.empty() && levels_.back().map && levels_.back().want_key; }
    void no_anchor(const YAML::Mark& m, YAML::anchor_t anchor) const {
        if (anchor != YAML::NullAnchor)
            fail(m, path(), "a YAML anchor (&name): aliases and anchors are not accepted, write the value out");
    }
    // A complete value (scalar, null, or a closed mapping or list) in the current level.
    void value(const YAML::Mark& m, YAML::anchor_t anchor) {
        no_anchor(m, anchor);
        if (at_key()) fail(m, path(), "a key must be plain text");
        if (!levels_.empty() && levels_.back().map) levels_.back().want_key = true;
    }
    void open(const YAML::Mark& m, YAML::anchor_t anchor, bool map) {
        no_anchor(m, anchor);
        if (at_key()) fail(m, path(), "a key must be plain text");
        if (int(levels_.size()) >= kMaxYamlDepth)
            fail(m, path(), "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels of mappings and lists");
        levels_.emplace_back();
        levels_.back().map = map;
    }
    void close() {
        levels_.pop_back();
        if (!levels_.empty() && levels_.back().map) levels_.back().want_key = true;
    }

    const std::string& file_;
    int documents_ = 0;
    std::vector<Level> levels_;
};

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
    try {
        std::istringstream in(text);
        YAML::Parser parser(in);
        Checker checker(file);
        while (parser.HandleNextDocument(checker)) {
        }
        return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw FileError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    }
}

YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
    return parse_yaml(read_input_file(path, what, kMaxYamlBytes), path);
}

}  // namespace orbvp
