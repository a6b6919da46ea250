// `orbvp wordlength IMAGES... -o OUTDIR`: the paper's Fig. 5. For every keypoint of the frames, the
// distance between a 31x31-patch point rotated with full-precision sin/cos (double, from the
// untruncated moments) and with the orientation unit's N-bit result (the model's fixed point),
// for N = 4..21. The difference of two rotations is a scaled rotation, so the error of point p
// is |p| * |(cos - cos_N, sin - sin_N)|: the worst point is a corner (+-15, +-15).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "platform/cli/commands.hpp"
#include "platform/config/model_params.hpp"
#include "modules/common/image_io.hpp"
#include "platform/host/input_error.hpp"
#include "platform/host/gnuplot.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/output/atomic_output.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

fs::path resolved(const fs::path& p) {
    std::error_code ec;
    return fs::weakly_canonical(fs::absolute(p), ec);
}

// True when `file` lies inside the folder `dir` (resolved: the output folder this command replaces).
bool inside(const fs::path& file, const fs::path& dir) {
    const fs::path f = resolved(file);
    return std::mismatch(dir.begin(), dir.end(), f.begin(), f.end()).first == dir.end();
}

// The images given and those of the folders given, leaving out the output folder's own (an
// earlier wordlength.png is no input frame).
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs, const std::string& outdir) {
    std::vector<std::string> files;
    const fs::path out = resolved(outdir);
    for (const auto& in : inputs) {
        if (inside(in, out))
            throw InputError(in + ": is inside the output folder " + outdir + ", which this command replaces");
        if (fs::is_directory(in)) {
            std::set<std::string> sorted;
            for (const auto& e : fs::directory_iterator(in))
                if (e.is_regular_file() && (e.path().extension() == ".png" || e.path().extension() == ".jpg") &&
                    !inside(e.path(), out))
                    sorted.insert(e.path().string());
            if (sorted.empty()) throw InputError(in + ": folder holds no .png or .jpg image");
            files.insert(files.end(), sorted.begin(), sorted.end());
        } else {
            files.push_back(in);
        }
    }
    return files;
}

}  // namespace

int run_wordlength(const WordlengthOptions& o) {
    try {
        ParamSet params = model_params(o.sets);
        OrbConfig cfg = OrbConfig::from(params);
        const auto files = expand_inputs(o.inputs, o.outdir);
        AtomicOutput out(o.outdir, "orbvp wordlength", "wordlength.csv");  // checked before the work
        GnuplotSession plot;
        std::vector<Moments> moments;
        for (const auto& f : files) {
            const GrayImage frame = load_gray_image(f);
            check_frame_size(frame.width, frame.height, cfg);
            const OrbExtractor ex(cfg);
            auto levels = ex.build_pyramid(frame);
            for (int k = 0; k < cfg.pyramid_levels; ++k)
                for (const auto& feat : ex.detect_level(k, std::move(levels[k])).features)
                    moments.push_back({feat.m10, feat.m01});
        }
        if (moments.empty()) throw InputError("no keypoints in the given frames");

        double mean_radius = 0;  // mean |p| over the 31x31 patch
        for (int y = -15; y <= 15; ++y)
            for (int x = -15; x <= 15; ++x) mean_radius += std::hypot(x, y);
        mean_radius /= 31.0 * 31.0;
        const double corner = 15.0 * std::sqrt(2.0);
        const double one = double(1 << cfg.orientation.frac_bits);

        std::string csv = "N,max_error,mean_error\n";
        double at8 = 0;
        for (int n = 4; n <= 21; ++n) {
            OrientationConfig oc = cfg.orientation;
            oc.word_length = n;
            double worst = 0, sum = 0;
            for (const auto& m : moments) {
                const double norm = std::hypot(double(m.m10), double(m.m01));
                const double c = norm > 0 ? m.m10 / norm : 1.0, s = norm > 0 ? m.m01 / norm : 0.0;
                const SinCos q = orientation(m.m10, m.m01, oc);
                const double e = std::hypot(c - q.cos_q / one, s - q.sin_q / one);
                worst = std::max(worst, e);
                sum += e;
            }
            char line[96];
            std::snprintf(line, sizeof line, "%d,%.6f,%.6f\n", n, worst * corner, sum / moments.size() * mean_radius);
            csv += line;
            if (n == 8) at8 = worst * corner;
        }

        write_text_file(out.staging() + "/wordlength.csv", csv);
        write_text_file(plot.file("wordlength.csv"), csv);
        plot.send(
            "set terminal pngcairo size 800,500\n"
            "set output 'wordlength.png'\n"
            "set datafile separator ','\n"
            "set title 'Orientation word length vs rotation error (" +
            std::to_string(moments.size()) + " keypoints, " + std::to_string(files.size()) +
            " frames)'\n"
            "set xlabel 'word length N (bits)'\nset ylabel 'error (pixels)'\n"
            "set logscale y\nset grid\nset key top right\n"
            "plot 'wordlength.csv' every ::1 using 1:2 with linespoints title 'max error', "
            "'' every ::1 using 1:3 with linespoints title 'mean error'\n");
        plot.finish();
        plot.take("wordlength.png", out.staging() + "/wordlength.png");
        out.commit();
        Verbosity::say(0,
                       "wordlength: %zu keypoints from %zu frames; N=8: max error %.4f px -> %s/wordlength.{csv,png}\n",
                       moments.size(), files.size(), at8, o.outdir.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "orbvp wordlength: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace orbvp
