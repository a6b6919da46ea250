// What every command throws for bad input (a file, a value, an output location) and the exit
// code it ends with; a ParamError (tlm/config) is bad input too.
#pragma once
#include <stdexcept>

namespace orbvp {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

constexpr int kExitBadInput = 2;

}  // namespace orbvp
