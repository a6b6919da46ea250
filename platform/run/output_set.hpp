// Which of a run's files it writes (`orbvp run --outputs`, a sweep spec's `outputs:`):
// report.json and trace.csv always; the feature CSVs, the traces (trace.json, trace.vcd,
// power.csv) and the pictures (timeline.png, power.png) when asked. A sweep point needs one
// row of results.csv, so writing every trace and starting gnuplot for it is most of its time.
#pragma once
#include <string>
#include <vector>

namespace orbvp {

struct OutputSet {
    bool features = true;  // features/frame_NNNN.csv
    bool traces = true;    // trace.json, trace.vcd, power.csv
    bool plots = true;     // timeline.png, power.png (gnuplot)

    // "all", "report" alone, or any of report, features, traces, plots: a comma list or several
    // words; throws ParamError naming `where` and the word it does not know.
    static OutputSet parse(const std::vector<std::string>& words, const std::string& where);
    // The words parse() reads back: "all", or "report" and those asked for.
    std::string text() const;
    static OutputSet report_only() { return {false, false, false}; }
    bool all() const { return features && traces && plots; }
};

}  // namespace orbvp
