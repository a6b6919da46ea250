#include "tlm/config/closest_names.hpp"

#include <algorithm>

namespace orbvp {
namespace {

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a substring);
// written here because the names are short and no Debian library offers it for std::string.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

std::string last_part(const std::string& s) {
    const std::size_t dot = s.rfind('.');
    return dot == std::string::npos ? s : s.substr(dot + 1);
}

}  // namespace

std::vector<std::string> closest_names(const std::string& name, const std::vector<std::string>& candidates,
                                       std::size_t max) {
    const std::size_t limit = std::max<std::size_t>(2, name.size() / 4);
    std::vector<std::pair<std::size_t, std::size_t>> near;  // distance, index
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const std::string& c = candidates[i];
        if (c == name) continue;
        std::size_t d = edit_distance(name, c);
        if (d > limit && name.find('.') == std::string::npos && last_part(c) == name) d = limit;
        if (d <= limit) near.emplace_back(d, i);
    }
    std::stable_sort(near.begin(), near.end());
    std::vector<std::string> out;
    for (std::size_t k = 0; k < near.size() && out.size() < max; ++k) out.push_back(candidates[near[k].second]);
    return out;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
    const std::vector<std::string> c = closest_names(name, candidates);
    if (c.empty()) return "";
    std::string s = " (did you mean ";
    for (std::size_t i = 0; i < c.size(); ++i)
        s += (i == 0 ? "" : i + 1 == c.size() ? " or " : ", ") + ("'" + c[i] + "'");
    return s + "?)";
}

}  // namespace orbvp
