// What every command throws for bad input it finds itself (a file, an output location; a
// ParamError, from tlm/config, is bad input in a value), the exit status bad input ends with, and
// how a command ends on an exception.
#pragma once
#include <string>

#include "tlm/config/param_set.hpp"

namespace orbvp {

class InputError : public BadInput {
public:
    using BadInput::BadInput;
};

constexpr int kExitBadInput = 2;

// Called in a catch (...) block: prints "program: message" and returns the exit status, 2 for
// bad input (BadInput), 1 for anything else.
int command_failed(const std::string& program);

}  // namespace orbvp
