// `orbvp extract IMAGE -o OUT.csv`: the reference model alone on one frame.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "platform/cli/commands.hpp"
#include "platform/config/model_params.hpp"
#include "modules/common/image_io.hpp"
#include "platform/host/input_error.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"  // write_text_file
#include "platform/output/output_paths.hpp"
#include "platform/report/feature_csv.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace {

// An earlier extract's OUT.json: the keys extract writes.
bool is_extract_sidecar(const std::filesystem::path& p) {
    std::string text;
    try {
        text = read_input_file(p.string(), "sidecar", 1u << 20);  // its own: a few KB of parameters
    } catch (const FileError&) {
        return false;
    }
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    return j.is_object() && j.contains("source") && j.contains("levels") && j.contains("parameters");
}

}  // namespace

int run_extract(const ExtractOptions& o) {
    try {
        ParamSet params = model_params(o.sets);
        const OrbConfig cfg = OrbConfig::from(params);
        // The outputs are checked (and their folder proved writable) before the work.
        if (o.output.back() == '/')
            throw InputError(o.output + ": names a folder; extract writes a file: give -o OUT.csv");
        const std::string csv = output_paths::normalized(o.output).string();
        AtomicFiles out({{csv, [](const std::filesystem::path& p) { return starts_with_line(p, kFeatureCsvHeader); }},
                         {sidecar_path(csv), is_extract_sidecar}},
                        {o.image});
        const GrayImage frame = load_gray_image(o.image);
        try {
            check_frame_size(frame.width, frame.height, cfg);
        } catch (const std::invalid_argument& e) {
            throw InputError(o.image + ": " + e.what());
        }
        const OrbExtractor extractor(cfg);
        const auto t0 = std::chrono::steady_clock::now();
        const ExtractResult r = extractor.extract(frame);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

        std::vector<Feature> all;
        std::vector<double> scale;
        nlohmann::json levels = nlohmann::json::array();
        for (std::size_t k = 0; k < r.levels.size(); ++k) {
            const auto& l = r.levels[k];
            all.insert(all.end(), l.features.begin(), l.features.end());
            scale.push_back(extractor.to_level0(int(k), 1));
            levels.push_back({{"level", k},
                              {"width", l.image.width},
                              {"height", l.image.height},
                              {"features", l.features.size()},
                              {"detected", l.detected},
                              {"dropped", l.dropped}});
        }
        // The CSV's format is fixed; the parameters in force go beside it.
        nlohmann::json meta = {{"source", o.image}, {"levels", levels}, {"parameters", params.to_json()}};
        write_text_file(out.staging(0), feature_csv(all, scale));
        write_text_file(out.staging(1), meta.dump(2) + "\n");
        out.commit();

        std::string counts;
        for (std::size_t k = 0; k < r.levels.size(); ++k)
            counts += " L" + std::to_string(k) + " " + std::to_string(r.levels[k].features.size());
        Verbosity::say(0, "%s: %dx%d,%s features, dropped %d, %.2f ms -> %s\n", o.image.c_str(), frame.width,
                       frame.height, counts.c_str(), r.total_dropped(), ms, csv.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "orbvp extract: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace orbvp
