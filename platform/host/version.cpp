#include "platform/host/version.hpp"

#ifndef ORBVP_VERSION
#error "ORBVP_VERSION (the project's version, platform/CMakeLists.txt) must be defined by the build"
#endif

namespace orbvp {

const char* orbvp_version() { return ORBVP_VERSION; }

}  // namespace orbvp
