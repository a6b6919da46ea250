#include "tlm/interconnect/address_decoder.hpp"

#include <algorithm>
#include <stdexcept>

#include "tlm/hex.hpp"

namespace orbvp {
namespace {

std::string range(const AxiRegion& r) { return "[" + hex(r.base) + ", " + hex(r.last()) + "]"; }

}  // namespace

void AddressDecoder::add(const std::string& name, std::uint64_t base, std::uint64_t size, unsigned port) {
    const std::string who = owner_ + ": region '" + name + "'";
    if (size == 0) throw std::invalid_argument(who + " has size 0");
    if (base + (size - 1) < base) throw std::invalid_argument(who + " wraps around the 64-bit address space");
    const AxiRegion r{name, base, size, port};
    for (const AxiRegion& o : regions_)
        if (r.base <= o.last() && o.base <= r.last())
            throw std::invalid_argument(who + " " + range(r) + " overlaps region '" + o.name + "' " + range(o));
    regions_.push_back(r);
    std::sort(regions_.begin(), regions_.end(), [](const auto& a, const auto& b) { return a.base < b.base; });
}

const AxiRegion* AddressDecoder::decode(std::uint64_t address) const {
    for (const AxiRegion& r : regions_)
        if (address >= r.base && address <= r.last()) return &r;
    return nullptr;
}

const AxiRegion* AddressDecoder::decode(const tlm::tlm_generic_payload& gp) const {
    const AxiRegion* r = decode(gp.get_address());
    if (r == nullptr) return nullptr;
    const unsigned len = gp.get_data_length();
    const unsigned sw = gp.get_streaming_width() ? gp.get_streaming_width() : len;
    const std::uint64_t span = std::max(1u, std::min(sw, len));
    return span - 1 <= r->last() - gp.get_address() ? r : nullptr;
}

std::pair<std::uint64_t, std::uint64_t> AddressDecoder::hole(std::uint64_t address) const {
    std::uint64_t lo = 0, hi = ~std::uint64_t(0);
    for (const AxiRegion& o : regions_) {
        if (o.last() < address) lo = std::max<std::uint64_t>(lo, o.last() + 1);
        if (o.base > address) hi = std::min<std::uint64_t>(hi, o.base - 1);
    }
    return {lo, hi};
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> AddressDecoder::windows(unsigned port, std::uint64_t start,
                                                                             std::uint64_t end) const {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> out;
    for (const AxiRegion& r : regions_)
        if (r.port == port && start <= r.size - 1)
            out.emplace_back(r.base + start, r.base + std::min<std::uint64_t>(end, r.size - 1));
    return out;
}

}  // namespace orbvp
