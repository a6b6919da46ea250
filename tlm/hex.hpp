// Addresses in messages, the way an engineer reads them: 0x40001000.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace orbvp {

inline std::string hex(std::uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
    return buf;
}

}  // namespace orbvp
