// A load from an address no region decodes: a data abort.
#include <cstdint>
#include <cstdio>

int main() {
    std::printf("before the data abort\n");
    std::fflush(stdout);
    return int(*reinterpret_cast<volatile std::uint32_t*>(0x30000000u));
}
