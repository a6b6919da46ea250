// The 48-byte feature record the Output Buffer holds and the DMA writes to DDR, little endian:
//   0 u16 x | 2 u16 y | 4 u8 level | 5 u8 reserved (0) | 6 u16 score
//   8 i32 sin_q | 12 i32 cos_q | 16 u8[32] descriptor (bit i = bit i%8 of byte i/8)
// The driver in sw/ decodes the same layout.
#pragma once
#include <cstdint>
#include <cstring>

#include "modules/common/feature.hpp"

namespace orbvp {

constexpr int kFeatureRecordBytes = 48;

inline void encode_record(const Feature& f, std::uint8_t* out) {
    auto put16 = [&](int at, std::uint32_t v) { out[at] = std::uint8_t(v); out[at + 1] = std::uint8_t(v >> 8); };
    auto put32 = [&](int at, std::uint32_t v) { put16(at, v & 0xFFFF); put16(at + 2, v >> 16); };
    put16(0, std::uint32_t(f.x));
    put16(2, std::uint32_t(f.y));
    out[4] = std::uint8_t(f.level);
    out[5] = 0;
    put16(6, std::uint32_t(f.score));
    put32(8, std::uint32_t(f.sin_q));
    put32(12, std::uint32_t(f.cos_q));
    std::memcpy(out + 16, f.descriptor.data(), 32);
}

inline Feature decode_record(const std::uint8_t* in) {
    auto get16 = [&](int at) { return std::uint32_t(in[at]) | std::uint32_t(in[at + 1]) << 8; };
    auto get32 = [&](int at) { return get16(at) | get16(at + 2) << 16; };
    Feature f;
    f.x = int(get16(0));
    f.y = int(get16(2));
    f.level = in[4];
    f.score = int(get16(6));
    f.sin_q = std::int32_t(get32(8));
    f.cos_q = std::int32_t(get32(12));
    std::memcpy(f.descriptor.data(), in + 16, 32);
    return f;
}

}  // namespace orbvp
