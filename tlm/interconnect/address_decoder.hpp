#pragma once
// The interconnect's address map: target windows that may not overlap, and the decode of an
// address or a burst to the window that holds it.

#include "tlm/interconnect/axi_region.hpp"

#include <tlm>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace orbvp {

class AddressDecoder {
public:
    // `owner` names the interconnect in error messages.
    explicit AddressDecoder(std::string owner) : owner_(std::move(owner)) {}

    // Maps [base, base+size) to target port `port`; throws std::invalid_argument on overlap
    // with an existing region (naming both) or an empty / wrapping range.
    void add(const std::string& name, std::uint64_t base, std::uint64_t size, unsigned port);
    const std::vector<AxiRegion>& regions() const { return regions_; }  // by base address

    const AxiRegion* decode(std::uint64_t address) const;  // nullptr on a miss
    // The region holding the whole burst (AXI bursts do not cross slaves), else nullptr.
    const AxiRegion* decode(const tlm::tlm_generic_payload& gp) const;
    // The unmapped range [first, last] around an address no region holds.
    std::pair<std::uint64_t, std::uint64_t> hole(std::uint64_t address) const;
    // The global ranges at which target port `port`'s local range [start, end] is mapped,
    // clipped to each of its windows.
    std::vector<std::pair<std::uint64_t, std::uint64_t>> windows(unsigned port, std::uint64_t start,
                                                                 std::uint64_t end) const;

private:
    std::string owner_;
    std::vector<AxiRegion> regions_;
};

}  // namespace orbvp
