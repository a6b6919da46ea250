#include "platform/sweep/require_expr.hpp"

#include <cctype>
#include <cstdlib>
#include <vector>

namespace orbvp {

struct RequireExpr::Node {
    enum Op { Num, Name, Neg, Not, Add, Sub, Mul, Div, Eq, Ne, Lt, Le, Gt, Ge, And, Or } op;
    double value = 0;
    std::string name;
    std::unique_ptr<Node> a, b;
    bool boolean() const { return op == Not || op >= Eq; }
    double eval(const std::map<std::string, double>& v) const {
        switch (op) {
        case Num: return value;
        case Name: return v.at(name);
        case Neg: return -a->eval(v);
        case Not: return a->eval(v) == 0;
        case Add: return a->eval(v) + b->eval(v);
        case Sub: return a->eval(v) - b->eval(v);
        case Mul: return a->eval(v) * b->eval(v);
        case Div: return a->eval(v) / b->eval(v);
        case Eq: return a->eval(v) == b->eval(v);
        case Ne: return a->eval(v) != b->eval(v);
        case Lt: return a->eval(v) < b->eval(v);
        case Le: return a->eval(v) <= b->eval(v);
        case Gt: return a->eval(v) > b->eval(v);
        case Ge: return a->eval(v) >= b->eval(v);
        case And: return a->eval(v) != 0 && b->eval(v) != 0;
        case Or: return a->eval(v) != 0 || b->eval(v) != 0;
        }
        return 0;
    }
};

namespace {

using NodeP = std::unique_ptr<RequireExpr::Node>;
using N = RequireExpr::Node;

class Parser {
public:
    Parser(const std::string& t, const RequireExpr::FigureCheck& check, std::set<std::string>& names)
        : t_(t), check_(check), names_(names) {}

    NodeP parse() {
        NodeP n = disjunction();
        skip();
        if (i_ < t_.size()) fail("unexpected '" + t_.substr(i_) + "'");
        if (!n->boolean()) fail_at(0, "is a number, not a condition (compare it: ... <= 16.7)");
        return n;
    }

private:
    [[noreturn]] void fail_at(std::size_t at, const std::string& what) const {
        throw std::invalid_argument("require \"" + t_ + "\": column " + std::to_string(at + 1) + ": " + what);
    }
    [[noreturn]] void fail(const std::string& what) const { fail_at(i_, what); }
    void skip() {
        while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    bool word(const char* w) {  // a keyword, not the prefix of a name
        skip();
        const std::size_t n = std::char_traits<char>::length(w);
        if (t_.compare(i_, n, w) != 0) return false;
        if (std::isalpha(static_cast<unsigned char>(w[0])) && i_ + n < t_.size() &&
            (std::isalnum(static_cast<unsigned char>(t_[i_ + n])) || t_[i_ + n] == '_'))
            return false;
        i_ += n;
        return true;
    }
    static NodeP make(N::Op op, NodeP a, NodeP b = nullptr) {
        auto n = std::make_unique<N>();
        n->op = op;
        n->a = std::move(a);
        n->b = std::move(b);
        return n;
    }
    NodeP logical(N::Op op, NodeP a, NodeP b, std::size_t at) {
        if (!a->boolean() || !b->boolean())
            fail_at(at, std::string(op == N::And ? "and" : "or") + " joins conditions, not numbers");
        return make(op, std::move(a), std::move(b));
    }
    NodeP disjunction() {
        NodeP n = conjunction();
        for (;;) {
            const std::size_t at = i_;
            if (!word("or") && !word("||")) return n;
            n = logical(N::Or, std::move(n), conjunction(), at);
        }
    }
    NodeP conjunction() {
        NodeP n = negation();
        for (;;) {
            const std::size_t at = i_;
            if (!word("and") && !word("&&")) return n;
            n = logical(N::And, std::move(n), negation(), at);
        }
    }
    NodeP negation() {
        skip();
        const std::size_t at = i_;
        if (word("not") || (t_.compare(i_, 2, "!=") != 0 && word("!"))) {
            NodeP a = negation();
            if (!a->boolean()) fail_at(at, "not applies to a condition");
            return make(N::Not, std::move(a));
        }
        return comparison();
    }
    NodeP comparison() {
        NodeP a = sum();
        static const std::pair<const char*, N::Op> ops[] = {{"==", N::Eq}, {"!=", N::Ne}, {"<=", N::Le},
                                                            {">=", N::Ge}, {"<", N::Lt},  {">", N::Gt}};
        for (const auto& [s, op] : ops) {
            const std::size_t at = i_;
            if (word(s)) {
                NodeP b = sum();
                if (a->boolean() || b->boolean()) fail_at(at, std::string(s) + " compares numbers");
                return make(op, std::move(a), std::move(b));
            }
        }
        return a;
    }
    NodeP sum() {
        NodeP n = product();
        for (;;) {
            if (word("+")) n = make(N::Add, std::move(n), product());
            else if (word("-")) n = make(N::Sub, std::move(n), product());
            else return n;
        }
    }
    NodeP product() {
        NodeP n = unary();
        for (;;) {
            if (word("*")) n = make(N::Mul, std::move(n), unary());
            else if (word("/")) n = make(N::Div, std::move(n), unary());
            else return n;
        }
    }
    NodeP unary() {
        if (word("-")) return make(N::Neg, unary());
        return primary();
    }
    NodeP primary() {
        skip();
        if (i_ >= t_.size()) fail("expected a figure, a number or '(' at the end");
        if (word("(")) {
            NodeP n = disjunction();
            if (!word(")")) fail("expected ')'");
            return n;
        }
        const char c = t_[i_];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            char* end = nullptr;
            const double v = std::strtod(t_.c_str() + i_, &end);
            if (end == t_.c_str() + i_) fail("bad number");
            i_ = std::size_t(end - t_.c_str());
            auto n = make(N::Num, nullptr);
            n->value = v;
            return n;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            const std::size_t at = i_;
            while (i_ < t_.size() &&
                   (std::isalnum(static_cast<unsigned char>(t_[i_])) || t_[i_] == '_' || t_[i_] == '.'))
                ++i_;
            const std::string name = t_.substr(at, i_ - at);
            if (const std::string why = check_(name); !why.empty()) fail_at(at, why);
            names_.insert(name);
            auto n = make(N::Name, nullptr);
            n->name = name;
            return n;
        }
        fail(std::string("unexpected '") + c + "'");
    }

    const std::string& t_;
    const RequireExpr::FigureCheck& check_;
    std::set<std::string>& names_;
    std::size_t i_ = 0;
};

}  // namespace

RequireExpr::RequireExpr(const std::string& text, const FigureCheck& check) : text_(text) {
    root_ = Parser(text_, check, names_).parse();
}
RequireExpr::~RequireExpr() = default;
RequireExpr::RequireExpr(RequireExpr&&) noexcept = default;
RequireExpr& RequireExpr::operator=(RequireExpr&&) noexcept = default;

bool RequireExpr::holds(const std::map<std::string, double>& values) const { return root_->eval(values) != 0; }

}  // namespace orbvp
