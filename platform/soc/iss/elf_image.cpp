#include "platform/soc/iss/elf_image.hpp"

#include <cstring>
#include <elf.h>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace orbvp {

ElfImage::ElfImage(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot read the firmware");
    const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto bad = [&](const std::string& what) {
        return std::runtime_error(path + ": not a firmware ELF (" + what + ")");
    };
    Elf32_Ehdr eh;
    if (file.size() < sizeof eh) throw bad("too short");
    std::memcpy(&eh, file.data(), sizeof eh);
    if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) throw bad("no ELF magic");
    if (eh.e_ident[EI_CLASS] != ELFCLASS32 || eh.e_ident[EI_DATA] != ELFDATA2LSB || eh.e_machine != EM_ARM)
        throw bad("expected a 32-bit little-endian ARM executable");
    if (eh.e_type != ET_EXEC) throw bad("expected an executable, linked for fixed addresses");
    if (eh.e_phentsize != sizeof(Elf32_Phdr) ||
        std::uint64_t(eh.e_phoff) + std::uint64_t(eh.e_phnum) * sizeof(Elf32_Phdr) > file.size())
        throw bad("program headers outside the file");
    entry_ = eh.e_entry;
    for (unsigned i = 0; i < eh.e_phnum; ++i) {
        Elf32_Phdr ph;
        std::memcpy(&ph, file.data() + eh.e_phoff + i * sizeof ph, sizeof ph);
        if (ph.p_type != PT_LOAD || ph.p_memsz == 0) continue;
        if (ph.p_filesz > ph.p_memsz || std::uint64_t(ph.p_offset) + ph.p_filesz > file.size())
            throw bad("segment " + std::to_string(i) + " outside the file");
        ElfSegment s;
        s.address = ph.p_paddr;
        s.memory_bytes = ph.p_memsz;
        s.bytes.assign(file.begin() + ph.p_offset, file.begin() + ph.p_offset + ph.p_filesz);
        segments_.push_back(std::move(s));
    }
    if (segments_.empty()) throw bad("no loadable segment");
}

}  // namespace orbvp
