#include "platform/sweep/sweep_plots.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "platform/host/gnuplot.hpp"
#include "platform/output/atomic_output.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

bool numeric(const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return !s.empty() && *end == '\0';
}

std::string quoted(const std::string& s) { return "'" + gnuplot_text(s) + "'"; }

std::string label(const std::string& f) { return figure_is_maximized(f) ? f + " (higher is better)" : f; }

// " low high" of a point's 5-95 % interval of `f` (sweep --uncertainty), or the value twice (no bar)
// when its study has none.
std::string interval_columns(const PointRecord& r, const std::string& f, double value) {
    const auto it = r.intervals.find(f);
    return it == r.intervals.end() ? " " + std::to_string(value) + " " + std::to_string(value)
                                   : " " + std::to_string(it->second.p5) + " " + std::to_string(it->second.p95);
}

// A plot's files, under the same fixed names in gnuplot's private folder and in OUTDIR/plots
// (kept there so the plot can be redrawn by hand: cd plots && gnuplot NAME.gp).
class PlotFiles {
public:
    PlotFiles(GnuplotSession& gnuplot, fs::path dir) : gnuplot_(gnuplot), dir_(std::move(dir)) {}
    void write(const std::string& name, const std::string& text) {
        write_text_file(gnuplot_.file(name), text);
        write_text_file((dir_ / name).string(), text);
    }
    // Saves the script `name`.gp and sends it, drawing `name`.png.
    void draw(const std::string& name, const std::string& script) {
        write(name + ".gp", script);
        gnuplot_.send(script + "reset session\n");
    }

private:
    GnuplotSession& gnuplot_;
    fs::path dir_;
};

void pareto_plot(PlotFiles& files, const SweepSpec& spec, const std::vector<PointRecord>& rs) {
    const std::string x = spec.objectives[0], y = spec.objectives.size() > 1 ? spec.objectives[1] : "";
    const bool bars = spec.uncertainty.on();  // each point's 5-95 % interval
    std::string all, front;
    std::vector<std::pair<double, double>> f;
    int i = 0;
    for (const auto& r : rs) {
        ++i;
        if (!r.completed()) continue;
        const double xv = r.figures.at(x), yv = y.empty() ? double(i) : r.figures.at(y);
        all += std::to_string(xv) + " " + std::to_string(yv);
        if (bars) all += interval_columns(r, x, xv) + (y.empty() ? "" : interval_columns(r, y, yv));
        all += "\n";
        if (r.pareto) f.emplace_back(xv, yv);
    }
    std::sort(f.begin(), f.end());
    for (const auto& [a, b] : f) front += std::to_string(a) + " " + std::to_string(b) + "\n";
    files.write("pareto_all.dat", all);
    files.write("pareto_front.dat", front);
    const std::string title = "Pareto front over " + std::to_string(spec.objectives.size()) + " objectives";
    files.draw("pareto",
               "set terminal pngcairo size 900,640\nset output 'pareto.png'\nset termoption noenhanced\nset title " +
                   quoted(title) + "\nset grid\nset key outside bottom center horizontal\n" +
                   "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n" + "set xlabel " + quoted(label(x)) +
                   "\nset ylabel " + quoted(y.empty() ? "point" : label(y)) + "\n" + "plot 'pareto_all.dat' " +
                   (!bars       ? std::string("using 1:2 with points pt 7 ps 0.8")
                    : y.empty() ? std::string("using 1:2:3:4 with xerrorbars pt 7 ps 0.8")
                                : std::string("using 1:2:3:4:5:6 with xyerrorbars pt 7 ps 0.8")) +
                   " lc rgb '#a0a0a0' title 'all points" + (bars ? " (5-95 % intervals)" : "") +
                   "', "
                   "'pareto_front.dat' using 1:2 with points pt 7 ps 1.4 lc rgb '#d62728' title 'Pareto front (over "
                   "every objective)'\n");
}

void parameter_plot(PlotFiles& files, const std::string& name, const std::string& key, std::size_t column,
                    const SweepSpec& spec, const std::vector<PointRecord>& rs) {
    bool all_numeric = true;
    for (const auto& r : rs) all_numeric = all_numeric && numeric(r.point.values[column].second);
    std::map<std::string, int> ordinal;       // a choice parameter: its values in order of appearance
    const bool bars = spec.uncertainty.on();  // each objective's value, then its 5-95 % interval
    std::string data;
    for (const auto& r : rs) {
        if (!r.completed()) continue;
        const std::string& v = r.point.values[column].second;
        if (!ordinal.count(v)) ordinal.emplace(v, int(ordinal.size()));
        data += all_numeric ? v : std::to_string(ordinal[v]);
        for (const auto& o : spec.objectives) {
            data += " " + std::to_string(r.figures.at(o));
            if (bars) data += interval_columns(r, o, r.figures.at(o));
        }
        data += " \"" + gnuplot_text(v) + "\"\n";
    }
    files.write(name + ".dat", data);
    const std::size_t n = spec.objectives.size();
    std::string gp =
        "set terminal pngcairo size " + std::to_string(360 * n + 80) + ",420\nset output '" + name +
        ".png'\nset termoption noenhanced\nset grid\nunset key\nset format x '%.3g'\nset xtics rotate by 30 right\n"
        "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nset multiplot layout 1," +
        std::to_string(n) + " title " + quoted("objectives against " + key + " (every point of the sweep)") + "\n";
    if (all_numeric) gp += "set xlabel " + quoted(key) + "\n";
    for (std::size_t i = 0; i < n; ++i) {
        gp += "set title " + quoted(label(spec.objectives[i])) + "\n";
        const std::size_t per = bars ? 3 : 1, c = 2 + per * i, label_column = 2 + per * n;
        gp += "plot '" + name + ".dat' using 1:" + std::to_string(c) +
              (bars ? ":" + std::to_string(c + 1) + ":" + std::to_string(c + 2) : "") +
              (all_numeric ? "" : ":xtic(" + std::to_string(label_column) + ")") + " with " +
              (bars ? "yerrorbars" : "points") + " pt 7 ps 1 lc rgb '#1f77b4'\n";
    }
    files.draw(name, gp + "unset multiplot\n");
}

}  // namespace

void plot_sweep(const std::string& outdir, const SweepSpec& spec, const std::vector<PointRecord>& records) {
    bool any = false;
    for (const auto& r : records) any = any || r.completed();
    if (!any) return;  // nothing to draw; results.csv says why
    const fs::path dir = fs::path(outdir) / "plots";
    fs::create_directories(dir);
    GnuplotSession gnuplot;
    PlotFiles files(gnuplot, dir);
    pareto_plot(files, spec, records);
    // The files of a parameter's plot are named after its key (a name from orbvp's table:
    // letters, digits, '_' and '.'), or by its position should a key ever hold anything else.
    const auto keys = spec.varied_keys();
    std::vector<std::string> names;
    for (std::size_t c = 0; c < keys.size(); ++c) {
        names.push_back(GnuplotSession::fixed_name(keys[c]) ? keys[c] : "parameter_" + std::to_string(c + 1));
        parameter_plot(files, names.back(), keys[c], c, spec, records);
    }
    gnuplot.finish();
    gnuplot.take("pareto.png", (fs::path(outdir) / "pareto.png").string());
    for (std::size_t c = 0; c < keys.size(); ++c)
        gnuplot.take(names[c] + ".png", (fs::path(outdir) / (keys[c] + ".png")).string());
}

}  // namespace orbvp
