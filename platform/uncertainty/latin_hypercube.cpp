#include "platform/uncertainty/latin_hypercube.hpp"

#include <random>
#include <utility>

namespace orbvp {

std::vector<std::vector<double>> latin_hypercube(std::size_t samples, std::size_t dims, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const auto unit = [&rng] { return double(rng() >> 11) * 0x1.0p-53; };  // [0, 1), 53 bits
    std::vector<std::vector<double>> points(samples, std::vector<double>(dims));
    std::vector<std::size_t> strata(samples);
    for (std::size_t d = 0; d < dims; ++d) {
        for (std::size_t i = 0; i < samples; ++i) strata[i] = i;
        for (std::size_t i = samples; i > 1; --i) std::swap(strata[i - 1], strata[rng() % i]);  // Fisher-Yates
        for (std::size_t i = 0; i < samples; ++i) points[i][d] = (double(strata[i]) + unit()) / double(samples);
    }
    return points;
}

}  // namespace orbvp
