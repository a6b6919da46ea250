// `orbvp explain OUTDIR [--json]`: the latency budget of a run.
#pragma once
#include <string>

namespace orbvp {

struct ExplainOptions {
    std::string outdir;  // an `orbvp run` output folder
    bool json = false;   // the same tables as JSON (docs/timing.md) instead of Markdown
};
int run_explain(const ExplainOptions& o);

}  // namespace orbvp
