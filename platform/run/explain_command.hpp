// `orbvp explain OUTDIR`: the latency budget of a run.
#pragma once
#include <string>

namespace orbvp {

struct ExplainOptions {
    std::string outdir;  // an `orbvp run` output folder
};
int run_explain(const ExplainOptions& o);

}  // namespace orbvp
