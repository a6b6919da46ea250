#include "platform/uncertainty/tornado_plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "platform/host/gnuplot.hpp"
#include "platform/output/atomic_output.hpp"

namespace orbvp {
namespace fs = std::filesystem;

const std::vector<std::string>& tornado_figures() {
    static const std::vector<std::string> f{"latency_ms", "energy_per_frame_mj"};
    return f;
}

std::string tornado_file(const std::string& figure) { return "tornado_" + figure + ".png"; }

namespace {

// The assumptions whose ends both ran, largest swing first, as "rank nominal at_low at_high 'key'".
std::string tornado_data(const nlohmann::json& fig, double nominal) {
    std::vector<std::pair<double, std::string>> rows;
    for (const auto& r : fig.value("ranked", nlohmann::json::array())) {
        if (!r.at("at_low").is_number() || !r.at("at_high").is_number()) continue;
        const double lo = r.at("at_low").get<double>(), hi = r.at("at_high").get<double>();
        rows.emplace_back(std::max(std::abs(lo - nominal), std::abs(hi - nominal)),
                          std::to_string(nominal) + " " + std::to_string(lo) + " " + std::to_string(hi) + " \"" +
                              gnuplot_text(r.at("key").get<std::string>()) + "\"");
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string data;
    for (std::size_t i = 0; i < rows.size(); ++i) data += std::to_string(i + 1) + " " + rows[i].second + "\n";
    return data;
}

}  // namespace

void plot_tornados(const std::string& outdir, const nlohmann::json& study) {
    GnuplotSession gnuplot;
    std::vector<std::string> drawn;
    for (const auto& f : tornado_figures()) {
        const nlohmann::json& fig = study.at("figures").at(f);
        if (!fig.at("nominal").is_number()) continue;
        const double nominal = fig.at("nominal").get<double>();
        const std::string data = tornado_data(fig, nominal);
        if (data.empty()) continue;
        const std::size_t rows = std::size_t(std::count(data.begin(), data.end(), '\n'));
        write_text_file(gnuplot.file(f + ".dat"), data);
        std::string gp =
            "set terminal pngcairo size 900," + std::to_string(160 + 36 * rows) + "\nset output '" + tornado_file(f) +
            "'\nset termoption noenhanced\nset title '" +
            gnuplot_text(f + ": each assumption at its range's ends, the rest at their values") + "'\nset xlabel '" +
            gnuplot_text(f) + "'\nset grid x\nset key outside bottom center horizontal\n" +
            "set yrange [0.3:" + std::to_string(rows + 0.7) + "]\nset style fill solid 0.7\n" + "set arrow from " +
            std::to_string(nominal) + ", graph 0 to " + std::to_string(nominal) + ", graph 1 nohead lc rgb '#000000'\n";
        if (fig.contains("paper"))
            gp += "set arrow from " + std::to_string(fig["paper"]["value"].get<double>()) + ", graph 0 to " +
                  std::to_string(fig["paper"]["value"].get<double>()) + ", graph 1 nohead dt 2 lw 2 lc rgb '#2ca02c'\n";
        // boxxyerror: x y xlow xhigh ylow yhigh, a bar from the nominal value to each end's
        const std::string d = "'" + f + ".dat'";
        gp += "plot " + d + " using 2:1:($3<$2?$3:$2):($3<$2?$2:$3):($1-0.35):($1+0.35):ytic(5) with boxxyerror " +
              "lc rgb '#1f77b4' title 'assumption at its low end', " + d +
              " using 2:1:($4<$2?$4:$2):($4<$2?$2:$4):($1-0.35):($1+0.35) with boxxyerror lc rgb '#d62728' title "
              "'assumption at its high end'" +
              (fig.contains("paper") ? ", NaN with lines dt 2 lw 2 lc rgb '#2ca02c' title 'paper'" : "") + "\n";
        gnuplot.send(gp + "reset session\n");
        drawn.push_back(f);
    }
    gnuplot.finish();
    for (const auto& f : drawn) gnuplot.take(tornado_file(f), (fs::path(outdir) / tornado_file(f)).string());
}

}  // namespace orbvp
