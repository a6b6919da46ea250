#include "tlm/sanitizer_main_stack.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ORBVP_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define ORBVP_ASAN 1
#endif

#ifdef ORBVP_ASAN
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>
#endif

namespace orbvp {

SanitizerMainStack::~SanitizerMainStack() {
#ifdef ORBVP_ASAN
    // A "switch" from the main stack to itself: the documented way to give ASan a stack's bounds.
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return;
    void* base = nullptr;
    size_t size = 0;
    const bool known = pthread_attr_getstack(&attr, &base, &size) == 0;
    pthread_attr_destroy(&attr);
    if (!known) return;
    void* fake_stack = nullptr;  // kept, not freed: a null here would drop the thread's fake stack
    __sanitizer_start_switch_fiber(&fake_stack, base, size);
    __sanitizer_finish_switch_fiber(fake_stack, nullptr, nullptr);
#endif
}

}  // namespace orbvp
