#include "platform/soc/iss/unicorn_api.hpp"

#include <dlfcn.h>
#include <string>

#include "platform/soc/iss/arm_iss.hpp"

namespace orbvp {

namespace {

template <class F>
void bind(void* lib, F& f, const char* name) {
    f = reinterpret_cast<F>(::dlsym(lib, name));
    if (!f) throw IssFault(std::string(ORBVP_UNICORN_LIBRARY ": no entry point ") + name);
}

UnicornApi load() {
    void* lib = ::dlopen(ORBVP_UNICORN_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!lib)
        throw IssFault(std::string("cpu.model=iss needs Unicorn, which cannot be loaded (") + ::dlerror() +
                       "): install it (Debian: libunicorn2)");
    UnicornApi api{};
#define ORBVP_UNICORN_BIND(name) bind(lib, api.name, "uc_" #name);
    ORBVP_UNICORN_ENTRY_POINTS(ORBVP_UNICORN_BIND)
#undef ORBVP_UNICORN_BIND
    return api;  // the library stays loaded for the process's life
}

}  // namespace

const UnicornApi& UnicornApi::get() {
    static const UnicornApi api = load();
    return api;
}

}  // namespace orbvp
