// A RAM3 entry, 16 bytes, little endian: what feature detection writes for each corner it keeps
// and what the orientation and descriptor modules read back.
//   0 u16 x | 2 u16 y | 4 u16 score | 6 u16 0 | 8 i32 m10 | 12 i32 m01
#pragma once
#include <cstdint>

#include "modules/common/little_endian.hpp"

namespace orbvp {

constexpr int kCornerEntryBytes = 16;

struct CornerEntry {
    int x = 0, y = 0, score = 0;
    std::int32_t m10 = 0, m01 = 0;
};

inline void encode_corner(const CornerEntry& e, std::uint8_t* out) {
    put_le16(out, std::uint32_t(e.x));
    put_le16(out + 2, std::uint32_t(e.y));
    put_le16(out + 4, std::uint32_t(e.score));
    put_le16(out + 6, 0);
    put_le32(out + 8, std::uint32_t(e.m10));
    put_le32(out + 12, std::uint32_t(e.m01));
}

inline CornerEntry decode_corner(const std::uint8_t* in) {
    return {int(get_le16(in)), int(get_le16(in + 2)), int(get_le16(in + 4)), std::int32_t(get_le32(in + 8)),
            std::int32_t(get_le32(in + 12))};
}

}  // namespace orbvp
