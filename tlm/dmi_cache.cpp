#include "tlm/dmi_cache.hpp"

#include <cstring>

#include "tlm/payload.hpp"

namespace orbvp {

bool DmiCache::access(tlm::tlm_fw_transport_if<>& target, tlm::tlm_command command, std::uint64_t address, void* data,
                      unsigned length, sc_core::sc_time& delay) {
    const bool write = command == tlm::TLM_WRITE_COMMAND;
    if (length == 0 || (!write && command != tlm::TLM_READ_COMMAND)) return false;
    const std::uint64_t last = address + length - 1;
    if (last < address) return false;
    const bool allowed = write ? grant_.is_write_allowed() : grant_.is_read_allowed();
    if (!(allowed && granted_.contains(address, last))) {
        if (refused_[write].contains(address, address) || !request(target, command, address)) return false;
        if (!granted_.contains(address, last)) return false;
    }
    std::uint8_t* p = grant_.get_dmi_ptr() + (address - granted_.start);
    if (write) std::memcpy(p, data, length);
    else std::memcpy(data, p, length);
    for (DirectAccessTap* t : taps_.taps) t->direct_access(write, length, delay);
    return true;
}

bool DmiCache::request(tlm::tlm_fw_transport_if<>& target, tlm::tlm_command command, std::uint64_t address) {
    const bool write = command == tlm::TLM_WRITE_COMMAND;
    prepare_payload(request_, command, address, nullptr, 0);
    taps_.taps.clear();
    grant_.init();
    request_.set_extension(&taps_);
    const bool granted = target.get_direct_mem_ptr(request_, grant_) && grant_.get_dmi_ptr();
    request_.clear_extension(&taps_);
    const Range range{grant_.get_start_address(), grant_.get_end_address()};
    if (granted) {
        granted_ = range;
    } else {
        granted_ = {};
        grant_.init();
    }
    const bool allowed = granted && (write ? grant_.is_write_allowed() : grant_.is_read_allowed());
    // Refused for this command: not asked again over the range the answer covers.
    if (!allowed) refused_[write] = range;
    return allowed;
}

void DmiCache::invalidate(std::uint64_t start, std::uint64_t end) {
    if (granted_.overlaps(start, end)) {
        granted_ = {};
        grant_.init();
    }
    for (Range& r : refused_)
        if (r.overlaps(start, end)) r = {};
}

}  // namespace orbvp
