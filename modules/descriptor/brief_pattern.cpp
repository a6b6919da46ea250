#include "modules/descriptor/brief_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <stdexcept>

#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace {

// 256 lines of four coordinates are 4 KB; the rest is room for comments.
constexpr std::uintmax_t kMaxPatternFileBytes = 1u << 20;

}  // namespace

BriefPattern gaussian_pattern(std::uint32_t seed, PatternRegion region) {
    std::mt19937 rng(seed);
    const double sigma = 31.0 / 5.0;
    auto uniform = [&] { return (double(rng()) + 0.5) / 4294967296.0; };
    auto gaussian = [&] {
        return std::lround(std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform()) * sigma);
    };
    // Square: each coordinate redrawn alone until it is in [-15, 15]; disc: the point redrawn
    // until it is in the circle.
    auto coordinate = [&] {
        for (;;) {
            const long c = gaussian();
            if (c >= -15 && c <= 15) return int(c);
        }
    };
    auto point = [&](int& x, int& y) {
        if (region == PatternRegion::Square) {
            x = coordinate();
            y = coordinate();
            return;
        }
        do {
            x = int(gaussian());
            y = int(gaussian());
        } while (x * x + y * y > 15 * 15);
    };
    BriefPattern p(kDescriptorBits);
    for (auto& pair : p) {
        do {
            point(pair.x1, pair.y1);
            point(pair.x2, pair.y2);
        } while (pair.x1 == pair.x2 && pair.y1 == pair.y2);  // a point against itself is no test
    }
    return p;
}

BriefPattern load_pattern(const std::string& path) {
    std::istringstream in(read_input_file(path, "BRIEF pattern file", kMaxPatternFileBytes));
    BriefPattern p;
    std::string line;
    for (int lineno = 1; std::getline(in, line); ++lineno) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream is(line);
        std::string first;
        if (!(is >> first)) continue;
        is.clear();
        is.str(line);
        PointPair pp;
        std::string extra;
        if (!(is >> pp.x1 >> pp.y1 >> pp.x2 >> pp.y2) || (is >> extra))
            throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected four integers x1 y1 x2 y2");
        for (int c : {pp.x1, pp.y1, pp.x2, pp.y2})
            if (c < -15 || c > 15)
                throw std::runtime_error(path + ":" + std::to_string(lineno) + ": coordinate " + std::to_string(c) +
                                         " outside the 31x31 patch [-15, 15]");
        p.push_back(pp);
    }
    if (p.size() != std::size_t(kDescriptorBits))
        throw std::runtime_error(path + ": " + std::to_string(p.size()) + " point pairs, expected " +
                                 std::to_string(kDescriptorBits));
    return p;
}

double pattern_radius(const BriefPattern& p) {
    double r = 0;
    for (const auto& q : p)
        r = std::max({r, std::hypot(double(q.x1), double(q.y1)), std::hypot(double(q.x2), double(q.y2))});
    return r;
}

}  // namespace orbvp
