// A 32-bit little-endian ARM executable's loadable segments and entry point. Written by hand
// over glibc's <elf.h> declarations: loading is reading two header tables, less code than
// wrapping libelf and no new dependency.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace orbvp {

struct ElfSegment {
    std::uint32_t address = 0;        // where it goes in the core's memory
    std::uint32_t memory_bytes = 0;   // its size there: the file bytes, then zeros (.bss)
    std::vector<std::uint8_t> bytes;  // the file's bytes
};

class ElfImage {
public:
    // Throws std::runtime_error naming the file and what is wrong with it.
    explicit ElfImage(const std::string& path);
    const std::string& path() const { return path_; }
    std::uint32_t entry() const { return entry_; }
    const std::vector<ElfSegment>& segments() const { return segments_; }

private:
    std::string path_;
    std::uint32_t entry_ = 0;
    std::vector<ElfSegment> segments_;
};

}  // namespace orbvp
