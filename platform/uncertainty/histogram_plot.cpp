#include "platform/uncertainty/histogram_plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "platform/host/gnuplot.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/uncertainty/tornado_plot.hpp"

namespace orbvp {
namespace fs = std::filesystem;

const std::vector<std::string>& histogram_figures() { return tornado_figures(); }

std::string histogram_file(const std::string& figure) { return "histogram_" + figure + ".png"; }

namespace {

// "centre count" per bin: sqrt(n) bins of equal width over the samples' span (one bin when they
// are all equal); counted here, so gnuplot only draws boxes.
std::string bins_data(const std::vector<double>& y, double& width) {
    const double lo = *std::min_element(y.begin(), y.end()), hi = *std::max_element(y.begin(), y.end());
    const std::size_t bins = hi > lo ? std::max<std::size_t>(5, std::size_t(std::sqrt(double(y.size())))) : 1;
    width = hi > lo ? (hi - lo) / double(bins) : std::max(1e-9, std::abs(lo) * 0.01);
    std::vector<std::size_t> count(bins, 0);
    for (double v : y) ++count[std::min(bins - 1, std::size_t((v - lo) / width))];
    std::string data;
    for (std::size_t b = 0; b < bins; ++b)
        data += std::to_string(lo + (double(b) + 0.5) * width) + " " + std::to_string(count[b]) + "\n";
    return data;
}

std::string line_at(double x, const std::string& style) {
    return "set arrow from " + std::to_string(x) + ", graph 0 to " + std::to_string(x) + ", graph 1 nohead " + style +
           "\n";
}

}  // namespace

void plot_histograms(const std::string& outdir, const nlohmann::json& study,
                     const std::map<std::string, std::vector<double>>& samples) {
    GnuplotSession gnuplot;
    std::vector<std::string> drawn;
    for (const auto& f : histogram_figures()) {
        const auto it = samples.find(f);
        if (it == samples.end() || it->second.empty()) continue;
        const nlohmann::json& fig = study.at("figures").at(f);
        double width = 0;
        write_text_file(gnuplot.file(f + "_bins.dat"), bins_data(it->second, width));
        std::string gp =
            "set terminal pngcairo size 900,500\nset output '" + histogram_file(f) +
            "'\nset termoption noenhanced\nset title '" +
            gnuplot_text(f + ": " + std::to_string(it->second.size()) + " samples over the assumptions ranges") +
            "'\nset xlabel '" + gnuplot_text(f) +
            "'\nset ylabel 'samples'\nset grid y\nset yrange [0:*]\nset style fill solid 0.6\n"
            "set boxwidth " +
            std::to_string(width * 0.9) + "\n";
        gp += line_at(fig.at("p5").get<double>(), "dt 3 lc rgb '#555555'") +
              line_at(fig.at("p95").get<double>(), "dt 3 lc rgb '#555555'");
        double xlo = *std::min_element(it->second.begin(), it->second.end()), xhi = xlo + width;
        xhi = std::max(xhi, *std::max_element(it->second.begin(), it->second.end()));
        if (fig.at("nominal").is_number()) {
            gp += line_at(fig["nominal"].get<double>(), "lc rgb '#000000'");
            xlo = std::min(xlo, fig["nominal"].get<double>());
            xhi = std::max(xhi, fig["nominal"].get<double>());
        }
        if (fig.contains("paper")) {
            xlo = std::min(xlo, fig["paper"]["value"].get<double>());
            xhi = std::max(xhi, fig["paper"]["value"].get<double>());
        }
        gp += "set xrange [" + std::to_string(xlo - width) + ":" + std::to_string(xhi + width) + "]\n";
        if (fig.contains("paper"))  // may lie far outside the samples: the x range takes it in
            gp += line_at(fig["paper"]["value"].get<double>(), "dt 2 lw 2 lc rgb '#2ca02c'");
        gp += "plot '" + f +
              "_bins.dat' using 1:2 with boxes lc rgb '#1f77b4' title 'samples', NaN with lines "
              "lc rgb '#000000' title 'nominal', NaN with lines dt 3 lc rgb '#555555' title '5 % and 95 %'" +
              std::string(fig.contains("paper") ? ", NaN with lines dt 2 lw 2 lc rgb '#2ca02c' title 'paper'" : "") +
              "\n";
        gnuplot.send(gp + "reset session\n");
        drawn.push_back(f);
    }
    gnuplot.finish();
    for (const auto& f : drawn) gnuplot.take(histogram_file(f), (fs::path(outdir) / histogram_file(f)).string());
}

}  // namespace orbvp
