#include "platform/sweep/sweep_plots.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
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

// An axis as a person reads it: a figure in words with its unit ("energy_per_frame_mj" ->
// "energy per frame (mJ)"), a parameter by its key with its unit ("clock.hz (MHz)"), and the
// factor its values are drawn at (hertz as MHz, bytes as KB).
struct Axis {
    std::string words;
    double scale = 1;
    std::string unit;
};

Axis axis_of(const std::string& key, bool figure) {
    struct Unit {
        const char* suffix;
        const char* unit;
        double scale;
    };
    static const Unit kUnits[] = {{"_ms", "ms", 1},       {"_mj", "mJ", 1},        {"_w", "W", 1},
                                  {"_fps", "FPS", 1},     {"_hz", "MHz", 1e-6},    {".hz", "MHz", 1e-6},
                                  {"_bytes", "KB", 1e-3}, {"_cycles", "cycles", 1}};
    static const std::map<std::string, std::string> kWords{
        {"aluts", "ALUTs"}, {"dsps", "DSPs"}, {"bram", "block RAM"}, {"m20k_blocks", "M20K blocks"}, {"avg", "mean"}};
    std::string name = key, unit;
    double scale = 1;
    for (const Unit& u : kUnits) {
        const std::string suffix = u.suffix;
        if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            name.erase(name.size() - suffix.size());
            unit = u.unit;
            scale = u.scale;
            break;
        }
    }
    if (figure) {  // words: each underscore-separated part, known abbreviations spelt out
        std::string words;
        for (std::size_t at = 0; at <= name.size();) {
            const std::size_t end = std::min(name.find('_', at), name.size());
            const std::string part = name.substr(at, end - at);
            const auto w = kWords.find(part);
            words += (words.empty() ? "" : " ") + (w == kWords.end() ? part : w->second);
            at = end + 1;
        }
        name = words;
    } else if (!unit.empty()) {
        name = key;
    }
    std::string words = name + (unit.empty() ? "" : " (" + unit + ")");
    if (figure && figure_is_maximized(key)) words += ", higher is better";
    return {words, scale, unit};
}

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

// " low high" of a point's 5-95 % interval of `f` (sweep --uncertainty), or the value twice (no
// bar) when its study has none; drawn at `scale`.
std::string interval_columns(const PointRecord& r, const std::string& f, double value, double scale) {
    const auto it = r.intervals.find(f);
    return it == r.intervals.end() ? " " + number(value * scale) + " " + number(value * scale)
                                   : " " + number(it->second.p5 * scale) + " " + number(it->second.p95 * scale);
}

// The point's values of the varied keys but `skip` ("clock.hz=203 MHz fast.threshold=20"), each
// in its axis's unit: a label.
std::string values_label(const PointRecord& r, std::size_t skip = std::size_t(-1)) {
    std::string text;
    for (std::size_t c = 0; c < r.point.values.size(); ++c) {
        if (c == skip) continue;
        const auto& [key, value] = r.point.values[c];
        const Axis a = axis_of(key, false);
        const std::string shown = numeric(value) && a.scale != 1
                                      ? number(std::strtod(value.c_str(), nullptr) * a.scale) + " " + a.unit
                                      : value;
        text += (text.empty() ? "" : " ") + key + "=" + shown;
    }
    text.erase(std::remove(text.begin(), text.end(), '"'), text.end());
    return text;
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
    const Axis ax = axis_of(x, true), ay = y.empty() ? Axis{"point", 1, ""} : axis_of(y, true);
    const bool bars = spec.uncertainty.on();  // each point's 5-95 % interval
    std::string all, front;
    std::vector<std::pair<std::pair<double, double>, std::string>> f;
    int i = 0;
    for (const auto& r : rs) {
        ++i;
        if (!r.completed()) continue;
        const double xv = r.figures.at(x) * ax.scale, yv = y.empty() ? double(i) : r.figures.at(y) * ay.scale;
        all += number(xv) + " " + number(yv);
        if (bars)
            all += interval_columns(r, x, r.figures.at(x), ax.scale) +
                   (y.empty() ? "" : interval_columns(r, y, r.figures.at(y), ay.scale));
        all += "\n";
        if (r.pareto) f.push_back({{xv, yv}, values_label(r)});
    }
    std::sort(f.begin(), f.end());
    for (const auto& [xy, text] : f) front += number(xy.first) + " " + number(xy.second) + " \"" + text + "\"\n";
    files.write("pareto_all.dat", all);
    files.write("pareto_front.dat", front);
    std::string objectives;
    for (const auto& o : spec.objectives) objectives += (objectives.empty() ? "" : ", ") + axis_of(o, true).words;
    const std::string title = "Pareto front over " + objectives;
    files.draw("pareto",
               "set terminal pngcairo size 900,640\nset output 'pareto.png'\nset termoption noenhanced\nset title " +
                   quoted(title) + "\nset grid\nset key outside bottom center horizontal\n" +
                   "set offsets graph 0.05, graph 0.15, graph 0.05, graph 0.05\n" + "set xlabel " + quoted(ax.words) +
                   "\nset ylabel " + quoted(ay.words) + "\n" + "plot 'pareto_all.dat' " +
                   (!bars       ? std::string("using 1:2 with points pt 7 ps 0.8")
                    : y.empty() ? std::string("using 1:2:3:4 with xerrorbars pt 7 ps 0.8")
                                : std::string("using 1:2:3:4:5:6 with xyerrorbars pt 7 ps 0.8")) +
                   " lc rgb '#a0a0a0' title 'all points" + (bars ? " (5-95 % intervals)" : "") +
                   "', "
                   "'pareto_front.dat' using 1:2 with points pt 7 ps 1.4 lc rgb '#d62728' title 'Pareto front (over "
                   "every objective)', 'pareto_front.dat' using 1:2:3 with labels left offset char 1,0.5 font ',8' "
                   "tc rgb '#d62728' notitle\n");
}

// Each objective against one varied parameter: one series per combination of the other varied
// parameters' values, so that a line shows what this parameter alone does.
void parameter_plot(PlotFiles& files, const std::string& name, const std::string& key, std::size_t column,
                    const SweepSpec& spec, const std::vector<PointRecord>& rs) {
    bool all_numeric = true, all_integer = true;
    for (const auto& r : rs) {
        const std::string& v = r.point.values[column].second;
        all_numeric = all_numeric && numeric(v);
        all_integer = all_integer && v.find_first_not_of("0123456789-") == std::string::npos;
    }
    const Axis ax = all_numeric ? axis_of(key, false) : Axis{key, 1, ""};
    std::map<std::string, int> ordinal;       // a choice parameter: its values in order of appearance
    std::vector<std::string> series;          // the other parameters' values, in order of appearance
    std::map<std::string, std::string> data;  // per series its points
    std::set<std::string> ticks;
    const bool bars = spec.uncertainty.on();  // each objective's value, then its 5-95 % interval
    const std::vector<Axis> axes = [&] {
        std::vector<Axis> a;
        for (const auto& o : spec.objectives) a.push_back(axis_of(o, true));
        return a;
    }();
    for (const auto& r : rs) {
        if (!r.completed()) continue;
        const std::string& v = r.point.values[column].second;
        if (!ordinal.count(v)) ordinal.emplace(v, int(ordinal.size()));
        const std::string other = values_label(r, column);
        if (!data.count(other)) series.push_back(other);
        std::string& d = data[other];
        const std::string at =
            all_numeric ? number(std::strtod(v.c_str(), nullptr) * ax.scale) : std::to_string(ordinal[v]);
        ticks.insert(at);
        d += at;
        for (std::size_t i = 0; i < spec.objectives.size(); ++i) {
            const std::string& o = spec.objectives[i];
            d += " " + number(r.figures.at(o) * axes[i].scale);
            if (bars) d += interval_columns(r, o, r.figures.at(o), axes[i].scale);
        }
        d += " \"" + gnuplot_text(v) + "\"\n";
    }
    std::string text;
    for (const auto& s : series) text += data[s] + "\n\n";  // one gnuplot data block (index) per series
    files.write(name + ".dat", text);
    const std::size_t n = spec.objectives.size();
    const bool keyed = series.size() > 1;
    std::string gp = "set terminal pngcairo size " + std::to_string(360 * n + 80) + "," +
                     std::to_string(keyed ? 420 + 16 * ((series.size() + 1) / 2) : 420) + "\nset output '" + name +
                     ".png'\nset termoption noenhanced\nset grid\n" +
                     (keyed ? "set key outside bottom center maxcols 2 font ',8'\n" : "unset key\n") +
                     "set format x '%.3g'\nset xtics rotate by 30 right\n";
    // An integer parameter with few values: a tick at each value, none between.
    if (all_numeric && all_integer && ticks.size() <= 16 && ax.scale == 1) {
        std::string list;
        for (const auto& t : ticks) list += (list.empty() ? "" : ", ") + t;
        gp += "set xtics (" + list + ")\n";
    }
    gp += "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nset multiplot layout 1," + std::to_string(n) +
          " title " + quoted("objectives against " + ax.words + " (every point of the sweep)") + "\n";
    gp += "set xlabel " + quoted(ax.words) + "\n";
    static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                     "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
    for (std::size_t i = 0; i < n; ++i) {
        gp += "set title " + quoted(axes[i].words) + "\nplot ";
        const std::size_t per = bars ? 3 : 1, c = 2 + per * i, label_column = 2 + per * n;
        for (std::size_t g = 0; g < series.size(); ++g)
            gp += std::string(g ? ", " : "") + "'" + name + ".dat' index " + std::to_string(g) +
                  " using 1:" + std::to_string(c) +
                  (bars ? ":" + std::to_string(c + 1) + ":" + std::to_string(c + 2) : "") +
                  (all_numeric ? "" : ":xtic(" + std::to_string(label_column) + ")") + " with " +
                  (bars ? "yerrorlines" : "linespoints") + " pt 7 ps 1 lc rgb '" + kColours[g % 10] + "' title " +
                  quoted(series[g].empty() ? key : series[g]);
        gp += "\n";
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
