// orbvp's version, as `orbvp --version` prints it and report.json records it: the version of
// the top CMakeLists.txt's project(), then "+" and `git describe --always --dirty` of the
// source tree when it was configured from a git checkout ("0.1.0+f0d48cc"), nothing otherwise.
// The description is taken at configure time: reconfigure to refresh it.
#pragma once

namespace orbvp {

const char* orbvp_version();

}  // namespace orbvp
