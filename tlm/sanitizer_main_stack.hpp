#pragma once
// Why: SystemC 2.3.4 tells AddressSanitizer about each coroutine switch, but announces its main
// coroutine's stack as empty (no base, size 0). After sc_start has run a process, ASan therefore
// no longer knows the main stack, cannot clear the frames a later exception unwinds, and reports
// false stack overflows in whatever runs there next (destructors during that unwinding). Held
// around sc_start, this object announces the main stack again when sc_start returns or throws.
// Outside an ASan build it does nothing.
namespace orbvp {

class SanitizerMainStack {
public:
    SanitizerMainStack() = default;
    SanitizerMainStack(const SanitizerMainStack&) = delete;
    SanitizerMainStack& operator=(const SanitizerMainStack&) = delete;
    ~SanitizerMainStack();
};

}  // namespace orbvp
