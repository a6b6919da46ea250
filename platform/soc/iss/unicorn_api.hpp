// Unicorn's entry points, loaded with dlopen when the first instruction-set simulator is made.
// libunicorn carries an emulator for every architecture it supports (19 MB, about 2 800 symbol
// relocations): linked into orbvp, every process paid for loading it, about 12 ms of CPU, though
// only cpu.model=iss uses it; a sweep point or `orbvp --help` now does not.
#pragma once
#include <unicorn/unicorn.h>

namespace orbvp {

// The entry points used, by their names without uc_: listed once for the members and the lookup.
#define ORBVP_UNICORN_ENTRY_POINTS(X) \
    X(open)                           \
    X(close)                          \
    X(ctl)                            \
    X(strerror)                       \
    X(mem_map_ptr)                    \
    X(mmio_map)                       \
    X(mem_read)                       \
    X(hook_add)                       \
    X(reg_read)                       \
    X(reg_write)                      \
    X(emu_start)                      \
    X(emu_stop)

struct UnicornApi {
#define ORBVP_UNICORN_MEMBER(name) decltype(&::uc_##name) name;
    ORBVP_UNICORN_ENTRY_POINTS(ORBVP_UNICORN_MEMBER)
#undef ORBVP_UNICORN_MEMBER

    // The library, loaded once (thread-safe); an IssFault naming it and dlerror's reason when it
    // cannot be loaded or lacks an entry point.
    static const UnicornApi& get();
};

}  // namespace orbvp
