// `orbvp calibrate`.
#pragma once
#include <string>

namespace orbvp {

struct CalibrateOptions {
    std::string spec, outdir;
    int jobs = 0;  // 0 = the machine's cores
};
int run_calibrate(const CalibrateOptions& o);

}  // namespace orbvp
