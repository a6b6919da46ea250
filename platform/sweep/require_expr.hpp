// The `require` condition of a `find:` spec: "skipped_frames == 0 and latency_ms <= 16.7".
// Figures by name (dotted paths too: modules.dma.stall_cycles), numbers, + - * /, comparisons
// (== != < <= > >=), and / or / not (also && || !), parentheses. Hand-written (about a hundred lines) because Debian's expression libraries
// (muparser) have no word operators and name an unknown variable only when evaluating, while a
// spec must be refused, with the column, before any point runs.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

namespace orbvp {

class RequireExpr {
public:
    struct Node;
    // What is wrong with a figure's name, "" when it is known.
    using FigureCheck = std::function<std::string(const std::string&)>;
    // Throws std::invalid_argument saying where and what when `text` does not parse, is not a
    // condition, or names a figure `check` refuses.
    RequireExpr(const std::string& text, const FigureCheck& check);
    ~RequireExpr();
    RequireExpr(RequireExpr&&) noexcept;
    RequireExpr& operator=(RequireExpr&&) noexcept;

    bool holds(const std::map<std::string, double>& values) const;
    const std::set<std::string>& names() const { return names_; }  // figures it reads
    const std::string& text() const { return text_; }

private:
    std::string text_;
    std::set<std::string> names_;
    std::unique_ptr<Node> root_;
};

}  // namespace orbvp
