// The 48-byte feature record the Output Buffer holds and the DMA writes to DDR, little endian:
//   0 u16 x | 2 u16 y | 4 u8 level | 5 u8 reserved (0) | 6 u16 score
//   8 i32 sin_q | 12 i32 cos_q | 16 u8[32] descriptor (bit i = bit i%8 of byte i/8)
// The driver in sw/ decodes the same layout.
#pragma once
#include <cstdint>
#include <cstring>

#include "modules/common/feature.hpp"
#include "modules/common/little_endian.hpp"

namespace orbvp {

constexpr int kFeatureRecordBytes = 48;

inline void encode_record(const Feature& f, std::uint8_t* out) {
    put_le16(out, std::uint32_t(f.x));
    put_le16(out + 2, std::uint32_t(f.y));
    out[4] = std::uint8_t(f.level);
    out[5] = 0;
    put_le16(out + 6, std::uint32_t(f.score));
    put_le32(out + 8, std::uint32_t(f.sin_q));
    put_le32(out + 12, std::uint32_t(f.cos_q));
    std::memcpy(out + 16, f.descriptor.data(), 32);
}

inline Feature decode_record(const std::uint8_t* in) {
    Feature f;
    f.x = int(get_le16(in));
    f.y = int(get_le16(in + 2));
    f.level = in[4];
    f.score = int(get_le16(in + 6));
    f.sin_q = std::int32_t(get_le32(in + 8));
    f.cos_q = std::int32_t(get_le32(in + 12));
    std::memcpy(f.descriptor.data(), in + 16, 32);
    return f;
}

}  // namespace orbvp
