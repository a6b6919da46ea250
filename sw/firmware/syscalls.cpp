// newlib's system calls on the bare core: stdout and stderr go to the port's console, the
// heap grows from the end of .bss (firmware.ld), and exit ends the run through the port.
#include <cerrno>
#include <cstdint>
#include <sys/stat.h>

#include "platform/soc/iss/port_map.hpp"
#include "sw/firmware/bare_metal_bus.hpp"

using orbvp::fw::port_write;
namespace port = orbvp::port;

extern "C" {
extern char __heap_start, __heap_end;

// What crti/crtbegin would give (the firmware links without start files: startup.S is its start).
void* __dso_handle = nullptr;
void _init() {}
void _fini() {}

[[noreturn]] void firmware_exit(int code) {
    port_write(port::EXIT, std::uint32_t(code));
    for (;;) asm volatile("wfi");  // the platform stops the core at EXIT
}

int _write(int, const char* p, int n) {
    for (int i = 0; i < n; ++i) port_write(port::CONSOLE_TX, std::uint8_t(p[i]));
    return n;
}

void* _sbrk(std::ptrdiff_t increment) {
    static char* end = &__heap_start;
    if (end + increment > &__heap_end) {
        errno = ENOMEM;
        return reinterpret_cast<void*>(-1);
    }
    char* old = end;
    end += increment;
    return old;
}

[[noreturn]] void _exit(int code) { firmware_exit(code == 0 ? 0 : int(port::EXIT_FAILURE_CODE)); }
int _read(int, char*, int) { return 0; }
int _close(int) { return -1; }
int _lseek(int, int, int) { return 0; }
int _isatty(int) { return 1; }
int _fstat(int, struct stat* st) {
    st->st_mode = S_IFCHR;
    return 0;
}
int _kill(int, int) {
    errno = EINVAL;
    return -1;
}
int _getpid() { return 1; }
}
