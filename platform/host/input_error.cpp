#include "platform/host/input_error.hpp"

#include <exception>
#include <iostream>

namespace orbvp {

int command_failed(const std::string& program) {
    try {
        throw;
    } catch (const BadInput& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return 1;
    }
}

}  // namespace orbvp
