#include "platform/uncertainty/latin_hypercube.hpp"

#include <random>
#include <utility>

#include "platform/sweep/sweep_spec.hpp"

namespace orbvp {

std::vector<std::vector<double>> latin_hypercube(std::size_t samples, const std::vector<std::string>& names,
                                                 std::uint64_t seed) {
    std::vector<std::vector<double>> points(samples, std::vector<double>(names.size()));
    std::vector<std::size_t> strata(samples);
    for (std::size_t d = 0; d < names.size(); ++d) {
        const std::uint64_t name = std::stoull(fnv1a(names[d]), nullptr, 16);
        std::seed_seq streams{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(name),
                              std::uint32_t(name >> 32)};
        std::mt19937_64 rng(streams);
        const auto unit = [&rng] { return double(rng() >> 11) * 0x1.0p-53; };  // [0, 1), 53 bits
        for (std::size_t i = 0; i < samples; ++i) strata[i] = i;
        for (std::size_t i = samples; i > 1; --i) std::swap(strata[i - 1], strata[rng() % i]);  // Fisher-Yates
        for (std::size_t i = 0; i < samples; ++i) points[i][d] = (double(strata[i]) + unit()) / double(samples);
    }
    return points;
}

}  // namespace orbvp
