// trace.json and trace.vcd of `orbvp run` on the default scenario: the trace-event structure,
// its tracks, timestamps that agree with report.json, and a waveform without a date, so two
// equal runs give byte-identical files.
#define BOOST_TEST_MODULE test_trace
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("trace");
    return t;
}

fs::path run_default(const std::string& name) {
    const fs::path out = tmp().dir / name;
    const auto r = orbvp::test::run_program(ORBVP_BIN, "run scenarios/default.yaml -o " + out.string(), tmp());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(trace_json_tracks_and_times_agree_with_the_report) {
    const fs::path out = run_default("a");
    const auto trace = nlohmann::json::parse(slurp(out / "trace.json"));
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    const auto& ev = trace.at("traceEvents");
    BOOST_REQUIRE(ev.is_array());
    std::map<int, std::string> tracks;
    std::vector<nlohmann::json> accel_frames, commands, irqs, power, cpu;
    for (const auto& e : ev) {
        BOOST_REQUIRE(e.contains("ph"));
        BOOST_REQUIRE(e.contains("name"));
        const std::string ph = e["ph"];
        BOOST_TEST((ph == "M" || ph == "X" || ph == "i" || ph == "C"), ph);
        if (ph == "M" && e["name"] == "thread_name") tracks[e["tid"].get<int>()] = e["args"]["name"];
        if (ph == "X") {
            BOOST_TEST(e["dur"].get<double>() >= 0.0);
            const std::string track = tracks.at(e["tid"].get<int>());
            const std::string name = e["name"];
            if (track == "orb accelerator" && name.rfind("frame ", 0) == 0) accel_frames.push_back(e);
            else if (track == "orb accelerator") commands.push_back(e);
            else if (track == "cpu0 (ARM task)") cpu.push_back(e);
        }
        if (ph == "i" && e["name"].get<std::string>().rfind("orb interrupt", 0) == 0) irqs.push_back(e);
        if (ph == "C") power.push_back(e);
    }
    for (const char* t :
         {"cpu0 (ARM task)", "orb accelerator", "interrupts", "dma", "resize", "feature_detection", "orientation",
          "gaussian", "descriptor", "bus: cpu0", "bus: camera", "bus: orb.dma", "bus: traffic"}) {
        bool found = false;
        for (const auto& [tid, name] : tracks) found = found || name == t;
        BOOST_TEST(found, "track " << t);
    }
    const auto& frames = report["frames"];
    BOOST_REQUIRE(accel_frames.size() == frames.size());
    BOOST_TEST(irqs.size() == frames.size());
    BOOST_TEST(cpu.size() == 4 * frames.size());       // wait, program + run, read back, track
    BOOST_TEST(commands.size() == frames.size() * 5);  // LOAD_FRAME, EXTRACT 0, RESIZE 1, EXTRACT 1, SIGNAL
    BOOST_TEST(!power.empty());
    // The kernel's clock period: whole picoseconds (4926 ps at 203 MHz), as the platform counts cycles.
    const double period_us = std::round(1e12 / report["parameters"]["clock.hz"].get<double>()) * 1e-6;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        // The accelerator's slice lasts the frame's latency, and its interrupt closes it.
        BOOST_TEST(accel_frames[i]["dur"].get<double>() == frames[i]["latency_ms"].get<double>() * 1e3,
                   boost::test_tools::tolerance(1e-6));
        BOOST_TEST(irqs[i]["ts"].get<double>() ==
                       accel_frames[i]["ts"].get<double>() + accel_frames[i]["dur"].get<double>(),
                   boost::test_tools::tolerance(1e-9));
        BOOST_TEST(accel_frames[i]["args"]["accelerator_cycles"] == frames[i]["accelerator_cycles"]);
        // Each command slice carries report.json's cycles and lasts them (within a cycle), at
        // its start cycle after the frame's first command.
        const auto& want = frames[i]["commands"];
        BOOST_REQUIRE(want.size() == 5u);
        const double t0 = commands[5 * i]["ts"].get<double>();
        for (std::size_t k = 0; k < want.size(); ++k) {
            const auto& got = commands[5 * i + k];
            BOOST_TEST(got["args"]["start_cycle"] == want[k]["start_cycle"]);
            BOOST_TEST(got["args"]["end_cycle"] == want[k]["end_cycle"]);
            BOOST_TEST(got["args"]["bound_by"] == want[k]["bound_by"]);
            const double cycles = want[k]["end_cycle"].get<double>() - want[k]["start_cycle"].get<double>();
            BOOST_TEST(std::abs(got["dur"].get<double>() / period_us - cycles) <= 1.0, got.dump());
            BOOST_TEST(std::abs((got["ts"].get<double>() - t0) / period_us - want[k]["start_cycle"].get<double>()) <=
                       1.0);
        }
    }
    std::set<std::string> names;
    for (const auto& c : commands) names.insert(c["name"].get<std::string>());
    BOOST_TEST((names == std::set<std::string>{"LOAD_FRAME", "EXTRACT 0", "RESIZE 1", "EXTRACT 1", "SIGNAL"}));
    // Commands lie inside their frame's slice.
    for (const auto& c : commands) {
        const auto& f = accel_frames.at(std::size_t(c["args"]["frame"].get<int>()));
        BOOST_TEST(c["ts"].get<double>() >= f["ts"].get<double>() - 1e-6);
    }
}

namespace {

struct Slice {
    std::string name;
    double ts, end;
    nlohmann::json args;
};

// The X events of every track, by track name, in file order.
std::map<std::string, std::vector<Slice>> slices_by_track(const nlohmann::json& ev) {
    std::map<int, std::string> names;
    for (const auto& e : ev)
        if (e["ph"] == "M" && e["name"] == "thread_name") names[e["tid"].get<int>()] = e["args"]["name"];
    std::map<std::string, std::vector<Slice>> out;
    for (const auto& e : ev)
        if (e["ph"] == "X")
            out[names.at(e["tid"].get<int>())].push_back(
                {e["name"], e["ts"].get<double>(), e["ts"].get<double>() + e["dur"].get<double>(), e["args"]});
    return out;
}

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

}  // namespace

BOOST_AUTO_TEST_CASE(block_tracks_nest_line_batches_and_holds_in_their_commands) {
    const fs::path out = run_default("blocks");
    const auto trace = nlohmann::json::parse(slurp(out / "trace.json"));
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    const auto tracks = slices_by_track(trace.at("traceEvents"));
    const std::size_t frames = report["frames"].size();
    const std::set<std::string> commands = {"LOAD_FRAME", "EXTRACT 0", "RESIZE 1", "EXTRACT 1", "SIGNAL"};
    // Every nested slice lies inside the command slice before it on its block's track.
    std::map<std::string, std::size_t> holds, lines;
    for (const char* block : {"dma", "resize", "feature_detection", "orientation", "gaussian", "descriptor"}) {
        const auto& t = tracks.at(block);
        const Slice* command = nullptr;
        for (const Slice& s : t) {
            if (commands.count(s.name)) {
                command = &s;
                continue;
            }
            BOOST_REQUIRE_MESSAGE(command, s.name);
            BOOST_TEST(s.ts >= command->ts - 1e-6, block << ": " << s.name);
            BOOST_TEST(s.end <= command->end + 1e-6, block << ": " << s.name);
            if (starts_with(s.name, "hold (")) ++holds[block];
            if (starts_with(s.name, "lines ")) {
                ++lines[block];
                BOOST_TEST(s.args["lines"].get<int>() <= 16);
            }
        }
    }
    // Detection and the Gaussian stage: every line of both levels in 16-line batches.
    const int batches = 30 + 25;  // 480 and 400 lines
    BOOST_TEST(lines["feature_detection"] == frames * batches);
    BOOST_TEST(lines["gaussian"] == frames * batches);
    // The descriptor: one hold per row of features, their features add up to the frame's.
    BOOST_TEST(holds["descriptor"] > frames * 100);
    int described = 0;
    for (const Slice& s : tracks.at("descriptor"))
        if (starts_with(s.name, "hold (")) described += s.args["features"].get<int>();
    int features = 0;
    for (const auto& f : report["frames"])
        for (const auto& n : f["features_per_level"]) features += n.get<int>();
    BOOST_TEST(described == features);
    // The DMA: LOAD_FRAME per frame, and stores that add up to the records written.
    int stored = 0;
    for (const Slice& s : tracks.at("dma"))
        if (starts_with(s.name, "store ")) stored += s.args["records"].get<int>();
    BOOST_TEST(stored == features);
    // Bus tracks: the DMA's transactions carry the frames in and the records out.
    std::uint64_t dma_bytes = 0;
    for (const Slice& s : tracks.at("bus: orb.dma")) dma_bytes += s.args["bytes"].get<std::uint64_t>();
    BOOST_TEST(dma_bytes == frames * 640 * 480 + std::uint64_t(features) * 48);
    BOOST_TEST(!tracks.at("bus: cpu0").empty());
    // Counters: power and the Output Buffer's fill, which never exceeds its capacity.
    std::size_t fill = 0;
    int peak = 0;
    for (const auto& e : trace["traceEvents"])
        if (e["ph"] == "C" && e["name"] == "output_buffer_fill") {
            ++fill;
            peak = std::max(peak, e["args"]["records"].get<int>());
        }
    BOOST_TEST(fill > 0u);
    BOOST_TEST(peak > 0);
    BOOST_TEST(peak <= report["parameters"]["output.buffer_records"].get<int>());
}

// LB1, LB2 and LB3 have tracks of their own: every line they shift in, in 16-line batches
// inside the EXTRACT that shifted it (which lies where report.json's command says), and on LB2
// and LB3 the descriptor's holds, whose held time is the Gaussian stage's hold stalls.
BOOST_AUTO_TEST_CASE(line_buffer_tracks_shift_every_line_and_hold_with_the_descriptor) {
    const fs::path out = run_default("line_buffers");
    const auto trace = nlohmann::json::parse(slurp(out / "trace.json"));
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    const auto tracks = slices_by_track(trace.at("traceEvents"));
    const auto& frames = report["frames"];
    const double period_us = std::round(1e12 / report["parameters"]["clock.hz"].get<double>()) * 1e-6;
    std::vector<double> frame_start;
    for (const Slice& s : tracks.at("orb accelerator"))
        if (starts_with(s.name, "frame ")) frame_start.push_back(s.ts);
    BOOST_REQUIRE(frame_start.size() == frames.size());
    std::size_t descriptor_holds = 0;
    for (const Slice& s : tracks.at("descriptor")) descriptor_holds += starts_with(s.name, "hold (");
    std::map<std::string, double> held_us;
    for (const char* lb : {"lb1", "lb2", "lb3"}) {
        BOOST_TEST_CONTEXT(lb) {
            BOOST_REQUIRE(tracks.count(lb));
            const Slice* command = nullptr;
            std::size_t extracts = 0, batches = 0, lines = 0, holds = 0;
            for (const Slice& s : tracks.at(lb)) {
                if (starts_with(s.name, "EXTRACT ")) {
                    // The k-th EXTRACT of the run: frame k / 2, its command 1 (level 0) or 3 (level 1).
                    const std::size_t f = extracts / 2, c = extracts % 2 ? 3 : 1;
                    const auto& want = frames[f]["commands"][c];
                    BOOST_TEST(s.name == "EXTRACT " + std::to_string(extracts % 2));
                    BOOST_TEST(s.ts >= frame_start[f] + want["start_cycle"].get<double>() * period_us - 1e-6);
                    BOOST_TEST(s.end <= frame_start[f] + (want["end_cycle"].get<double>() + 1) * period_us);
                    command = &s;
                    ++extracts;
                    continue;
                }
                BOOST_REQUIRE_MESSAGE(command, s.name);
                BOOST_TEST(s.ts >= command->ts - 1e-6, s.name);
                BOOST_TEST(s.end <= command->end + 1e-6, s.name);
                if (starts_with(s.name, "lines ")) {
                    ++batches;
                    lines += s.args["lines"].get<std::size_t>();
                    BOOST_TEST(s.args["lines"].get<int>() <= 16);
                } else {
                    BOOST_TEST(s.name.find("hold") != std::string::npos, s.name);
                    holds += s.args["holds"].get<std::size_t>();
                    held_us[lb] += s.args["held_us"].get<double>();
                }
            }
            BOOST_TEST(extracts == 2 * frames.size());
            BOOST_TEST(lines == frames.size() * (480 + 400));
            BOOST_TEST(batches == frames.size() * (30 + 25));
            // LB1 is never held; LB2 and LB3 once per row of features, as the descriptor works.
            BOOST_TEST(holds == (std::string(lb) == "lb1" ? 0 : descriptor_holds));
        }
    }
    const auto& stalls = report["modules"]["gaussian"]["stall_cycles_by_cause"];
    const double held_cycles = stalls["descriptor_hold"].get<double>() + stalls["output_buffer"].get<double>();
    BOOST_TEST(held_cycles > 0);
    for (const char* lb : {"lb2", "lb3"})
        BOOST_TEST(held_us[lb] / period_us == held_cycles, boost::test_tools::tolerance(0.005));
}

BOOST_AUTO_TEST_CASE(equal_runs_give_equal_waveforms) {
    const fs::path a = run_default("a2"), b = run_default("b2");
    const std::string vcd = slurp(a / "trace.vcd");
    BOOST_TEST(vcd.find("$date") == std::string::npos);
    BOOST_TEST(vcd.find("$timescale") != std::string::npos);
    BOOST_TEST(vcd == slurp(b / "trace.vcd"));
    // The signals, each in its SystemC module's scope (each scope once, every one closed): each
    // block's busy, the Control Unit's, a bus grant per initiator, the line counters and both
    // interrupts; and what they did over the 8 frames.
    std::map<std::string, std::string> id;  // soc.orb.dma.busy -> VCD identifier
    std::set<std::string> scopes;
    std::vector<std::string> open;
    std::istringstream in(vcd);
    std::string line;
    bool once = true;
    while (std::getline(in, line) && line != "$enddefinitions $end") {
        std::istringstream w(line);
        std::string var, wire, width, code, name;
        if (w >> var && var == "$scope" && w >> wire >> name) {
            open.push_back(name);
            std::string path;
            for (const auto& o : open) path += (path.empty() ? "" : ".") + o;
            once = scopes.insert(path).second && once;
        } else if (var == "$upscope") {
            BOOST_REQUIRE(!open.empty());
            open.pop_back();
        } else if (var == "$var" && w >> wire >> width >> code >> name) {
            std::string path;
            for (const auto& o : open) path += o + ".";
            id[path + name] = code;
        }
    }
    BOOST_TEST(open.empty());
    BOOST_TEST(once);
    BOOST_TEST(scopes.count("soc.orb.descriptor"));
    for (const char* s : {"soc.orb.irq", "soc.camera.irq", "soc.orb.busy", "soc.orb.dma.busy", "soc.orb.resize.busy",
                          "soc.orb.feature_detection.busy", "soc.orb.orientation.busy", "soc.orb.gaussian.busy",
                          "soc.orb.descriptor.busy", "soc.orb.feature_detection.line", "soc.orb.gaussian.line",
                          "soc.axi.grant_cpu0", "soc.axi.grant_camera", "soc.axi.grant_orb_dma",
                          "soc.axi.grant_traffic", "soc.orb.lb2.hold", "soc.orb.lb3.hold"})
        BOOST_TEST(id.count(s), "signal " << s);
    std::map<std::string, int> rises;
    std::map<std::string, int> max_line;
    std::uint64_t last_time = 0;
    bool ordered = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '$') continue;
        if (line[0] == '#') {
            const std::uint64_t t = std::stoull(line.substr(1));
            ordered = ordered && t >= last_time;
            last_time = t;
            continue;
        }
        for (const auto& [name, code] : id) {
            if (line[0] == '1' && line.substr(1) == code) ++rises[name];
            if (line[0] == 'b' && line.substr(line.find(' ') + 1) == code)
                max_line[name] = std::max(max_line[name], std::stoi(line.substr(1, line.find(' ') - 1), nullptr, 2));
        }
    }
    BOOST_TEST(ordered);
    BOOST_TEST(rises["soc.orb.irq"] == 8);
    BOOST_TEST(rises["soc.camera.irq"] >= 8);
    BOOST_TEST(rises["soc.axi.grant_orb_dma"] >= 8);
    BOOST_TEST(rises["soc.axi.grant_cpu0"] >= 8);
    BOOST_TEST(rises["soc.axi.grant_traffic"] == 0);         // no background traffic in the default scenario
    BOOST_TEST(rises["soc.orb.descriptor.busy"] > 8 * 100);  // a rise per hold
    BOOST_TEST(rises["soc.orb.lb2.hold"] == rises["soc.orb.lb3.hold"]);  // held together, once per row of features
    BOOST_TEST(rises["soc.orb.lb3.hold"] > 8 * 100);
    BOOST_TEST(max_line["soc.orb.feature_detection.line"] == 479);
    BOOST_TEST(max_line["soc.orb.gaussian.line"] == 479);
    BOOST_TEST(slurp(a / "trace.json") == slurp(b / "trace.json"));
}

BOOST_AUTO_TEST_CASE(timeline_png_is_a_gantt_chart_of_the_first_frame) {
    const fs::path out = run_default("timeline");
    const std::string png = slurp(out / "timeline.png");
    // A PNG: its signature, then the IHDR chunk with the image's size (big-endian).
    BOOST_REQUIRE(png.size() > 1000u);
    BOOST_TEST(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    BOOST_TEST(png.compare(12, 4, "IHDR") == 0);
    auto be32 = [&](std::size_t at) {
        return (std::uint32_t(std::uint8_t(png[at])) << 24) | (std::uint32_t(std::uint8_t(png[at + 1])) << 16) |
               (std::uint32_t(std::uint8_t(png[at + 2])) << 8) | std::uint32_t(std::uint8_t(png[at + 3]));
    };
    BOOST_TEST(be32(16) == 1200u);
    BOOST_TEST(be32(20) > 300u);  // a row per block, the commands, the ARM task and the bus
    BOOST_TEST(png.find("IEND") != std::string::npos);
    // orbvp's marker lists it (it is replaced by the next run), and no gnuplot script is left.
    BOOST_TEST(slurp(out / ".orbvp-output").find("timeline.png") != std::string::npos);
    BOOST_TEST(!fs::exists(out / "timeline.gp"));
}
