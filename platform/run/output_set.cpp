#include "platform/run/output_set.hpp"

#include <sstream>

#include "tlm/config/param_set.hpp"

namespace orbvp {

OutputSet OutputSet::parse(const std::vector<std::string>& words, const std::string& where) {
    OutputSet s = report_only();
    bool any = false;
    for (const std::string& list : words) {
        std::stringstream in(list);
        for (std::string w; std::getline(in, w, ',');) {
            any = true;
            if (w == "all") s = OutputSet{};
            else if (w == "features") s.features = true;
            else if (w == "traces") s.traces = true;
            else if (w == "plots") s.plots = true;
            else if (w != "report")
                throw ParamError(where + ": '" + w +
                                 "' is no output (expected report, features, traces, plots or all; report.json "
                                 "and trace.csv are always written)");
        }
    }
    if (!any) throw ParamError(where + ": no outputs given (expected report, features, traces, plots or all)");
    return s;
}

std::string OutputSet::text() const {
    if (all()) return "all";
    std::string t = "report";
    if (features) t += ",features";
    if (traces) t += ",traces";
    if (plots) t += ",plots";
    return t;
}

}  // namespace orbvp
