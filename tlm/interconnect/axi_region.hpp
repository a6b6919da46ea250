#pragma once
#include <cstdint>
#include <string>

namespace orbvp {

// One window of the address map: [base, base + size) reaches target port `port` at offset 0.
struct AxiRegion {
    std::string name;
    std::uint64_t base;
    std::uint64_t size;
    unsigned port;  // index on the interconnect's initiators_out
    std::uint64_t last() const { return base + size - 1; }
};

}  // namespace orbvp
