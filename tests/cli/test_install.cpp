// The installed package as a team uses it: `cmake --install` of this build into a fresh prefix
// puts the program, libraries, headers, scenarios, frames and technology file in their places;
// examples/custom_task configures against it out of tree (find_package(orbvp)), builds and runs
// `custom_task SCENARIO -o OUTDIR` (installed beside orbvp, from another folder) on the bundled
// frames, giving the standard OUTDIR with its
// own per-frame thresholds, which the accelerator really used (features equal `orbvp extract`
// at that threshold), without SystemC's banner. A consumer of orbvp::model and orbvp::sw (the
// driver and HAL) builds without SystemC; without SystemC the platform component is reported not
// found rather than failing; a project that includes orbvp with add_subdirectory gets its
// libraries but not its tests, RTL models or synthesis.
#define BOOST_TEST_MODULE test_install
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

#if !defined(ORBVP_CMAKE) || !defined(ORBVP_BUILD_DIR) || !defined(ORBVP_SOURCE_DIR) || !defined(ORBVP_CONFIGURE_ARGS)
#error "the build defines ORBVP_CMAKE, ORBVP_BUILD_DIR, ORBVP_SOURCE_DIR and ORBVP_CONFIGURE_ARGS"
#endif

namespace fs = std::filesystem;
using orbvp::test::CliRun;
using orbvp::test::run_program;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& scratch() {
    static const orbvp::test::ScratchDir s("install");
    return s;
}
fs::path prefix() { return scratch().dir / "prefix"; }
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// `cmake ARGS`, failing the test with its output when it fails.
void cmake(const std::string& args) {
    const CliRun r = run_program(ORBVP_CMAKE, args, scratch());
    BOOST_TEST_REQUIRE(r.code == 0, "cmake " << args << ":\n" << r.output());
}

// Configures and builds the project in `source` against the installed prefix.
fs::path build_against_prefix(const fs::path& source, const std::string& name) {
    const fs::path build = scratch().dir / name;
    cmake("-S " + q(source) + " -B " + q(build) + " -DCMAKE_PREFIX_PATH=" + q(prefix()) + " " ORBVP_CONFIGURE_ARGS);
    cmake("--build " + q(build) + " -j2");
    return build;
}

void install_once() {
    static bool done = false;
    if (done) return;
    cmake("--install " + q(ORBVP_BUILD_DIR) + " --prefix " + q(prefix()));
    done = true;
}

}  // namespace

BOOST_AUTO_TEST_CASE(install_tree) {
    install_once();
    for (const char* f : {"bin/orbvp", "include/orbvp/platform/run/scenario_run.hpp", "include/orbvp/sw/hal/bus_io.hpp",
                          "include/orbvp/modules/feature_extractor/orb_extractor.hpp",
                          "share/orbvp/scenarios/default.yaml", "share/orbvp/scenarios/tech/stratix_v.yaml",
                          "share/orbvp/scenarios/frames/PROVENANCE.md", "share/orbvp/report.schema.json",
                          "share/bash-completion/completions/orbvp", "share/zsh/site-functions/_orbvp"})
        BOOST_TEST(fs::is_regular_file(prefix() / f), f);
    BOOST_TEST(fs::is_directory(prefix() / "share/orbvp/scenarios/frames/tum_fr3_office"));
    bool config = false, version = false, model = false;
    int rooms = 0;  // platform/'s rooms, a library each: host at the bottom to cli at the top
    for (const auto& e : fs::recursive_directory_iterator(prefix())) {
        const std::string n = e.path().filename().string();
        config |= n == "orbvpConfig.cmake";
        version |= n == "orbvpConfigVersion.cmake";
        model |= n == "liborbvp_model.a";
        rooms += n == "liborbvp_platform_host.a" || n == "liborbvp_platform_cli.a";
    }
    BOOST_TEST(config);
    BOOST_TEST(version);
    BOOST_TEST(model);
    BOOST_TEST(rooms == 2);
    // The installed program runs the installed default scenario from any folder.
    const fs::path cwd = scratch().dir / "anywhere", out = scratch().dir / "orbvp_out";
    fs::create_directories(cwd);
    const CliRun r = run_program((prefix() / "bin/orbvp").string(),
                                 "run " + q(prefix() / "share/orbvp/scenarios/default.yaml") + " -o " + q(out),
                                 scratch(), cwd.string());
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(fs::is_regular_file(out / "report.json"));
}

BOOST_AUTO_TEST_CASE(custom_task_out_of_tree) {
    install_once();
    const fs::path build =
        build_against_prefix(fs::path(ORBVP_SOURCE_DIR) / "examples/custom_task", "custom_task_build");
    cmake("--install " + q(build) + " --prefix " + q(prefix()));
    // Run from a folder of its own: the bundled data comes from the install tree.
    const fs::path share = prefix() / "share/orbvp", out = scratch().dir / "custom_out",
                   cwd = scratch().dir / "elsewhere";
    fs::create_directories(cwd);
    const CliRun r = run_program((prefix() / "bin/custom_task").string(),
                                 q(share / "scenarios/default.yaml") + " -o " + q(out) + " --target-features 1000",
                                 scratch(), cwd.string());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    BOOST_TEST(r.output().find("Copyright (c) 1996") == std::string::npos, "SystemC's banner:\n" << r.output());

    // The standard OUTDIR.
    for (const char* f : {"report.json", "trace.csv", "trace.vcd"}) BOOST_TEST(fs::is_regular_file(out / f), f);
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    BOOST_TEST_REQUIRE(report["frames"].size() == 8u);
    BOOST_TEST(report["summary"]["energy_per_frame_mj"].get<double>() > 0.0);
    BOOST_TEST(report["resources"]["total"]["aluts"].get<double>() > 0.0);

    // The task's own lines: the threshold of each frame and what it found.
    const std::regex line("frame (\\d+): fast.threshold (\\d+), (\\d+) features");
    std::vector<int> thresholds, found;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), line); it != std::sregex_iterator(); ++it) {
        BOOST_TEST(std::stoi((*it)[1]) == int(thresholds.size()));
        thresholds.push_back(std::stoi((*it)[2]));
        found.push_back(std::stoi((*it)[3]));
    }
    BOOST_TEST_REQUIRE(thresholds.size() == 8u, r.out);
    BOOST_TEST(thresholds[0] == 20);  // the scenario's fast.threshold for the first frame
    for (std::size_t i = 0; i < 8; ++i) {
        int sum = 0;
        for (const auto& n : report["frames"][i]["features_per_level"]) sum += n.get<int>();
        BOOST_TEST(sum == found[i], "frame " << i);
        const std::string csv = slurp(out / "features" / ("frame_000" + std::to_string(i) + ".csv"));
        BOOST_TEST(std::count(csv.begin(), csv.end(), '\n') == found[i] + 1, "frame " << i);
    }
    // 20 finds ~1700 features on these frames: the task raises it and ends nearer its target.
    BOOST_TEST(thresholds[7] > thresholds[0]);
    BOOST_TEST(std::abs(found[7] - 1000) < std::abs(found[0] - 1000));

    // The accelerator used the task's threshold: the last frame equals the reference model's.
    const std::string source = report["frames"][7]["source"].get<std::string>();
    const fs::path image = fs::path(source).is_absolute() ? fs::path(source) : share / source;
    const fs::path ref = scratch().dir / "ref.csv";
    const CliRun x =
        run_program((prefix() / "bin/orbvp").string(),
                    "extract " + q(image) + " --set fast.threshold=" + std::to_string(thresholds[7]) + " -o " + q(ref),
                    scratch(), cwd.string());
    BOOST_TEST_REQUIRE(x.code == 0, x.output());
    BOOST_TEST(slurp(ref) == slurp(out / "features" / "frame_0007.csv"));
}

BOOST_AUTO_TEST_CASE(model_component_without_systemc) {
    install_once();
    const fs::path src = scratch().dir / "model_consumer";
    fs::create_directories(src);
    std::ofstream(src / "CMakeLists.txt") << "cmake_minimum_required(VERSION 3.25)\nproject(model_consumer CXX)\n"
                                             "set(CMAKE_CXX_STANDARD 17)\n"
                                             "find_package(orbvp 0.1 REQUIRED COMPONENTS model)\n"
                                             "if(TARGET orbvp::platform OR TARGET PkgConfig::SYSTEMC)\n"
                                             "  message(FATAL_ERROR \"the model component loaded SystemC\")\nendif()\n"
                                             "add_executable(model_consumer main.cpp)\n"
                                             "target_link_libraries(model_consumer PRIVATE orbvp::model orbvp::sw)\n"
                                             "target_compile_definitions(model_consumer PRIVATE "
                                             "FRAMES=\"${orbvp_DATA_DIR}/"
                                             "scenarios/frames/tum_fr3_office\")\n";
    // A bundled photograph read with the model's image reader, a missing one refused, and a
    // synthetic frame of bright squares on dark (every square's corners are FAST corners).
    std::ofstream(src / "main.cpp") << "#include <cstdio>\n#include <filesystem>\n#include "
                                       "\"modules/common/image_io.hpp\"\n"
                                       "#include \"modules/feature_extractor/orb_extractor.hpp\"\n"
                                       "#include \"sw/hal/linux_mmio_bus.hpp\"\n#include \"tlm/config/param_set.hpp\"\n"
                                       "int main() {\n  orbvp::ParamSet p;\n  orbvp::OrbConfig::declare(p);\n"
                                       "  const orbvp::OrbExtractor orb(orbvp::OrbConfig::from(p));\n"
                                       "  for (const auto& f : std::filesystem::directory_iterator(FRAMES)) {\n"
                                       "    const orbvp::GrayImage photo = orbvp::load_gray_image(f.path().string());\n"
                                       "    std::printf(\"%dx%d %d\\n\", photo.width, photo.height, "
                                       "orb.extract(photo).total_features());\n"
                                       "    if (photo.width != 640 || orb.extract(photo).total_features() == 0) return "
                                       "1;\n"
                                       "  }\n"
                                       "  try {\n    orbvp::load_gray_image(\"no_such_frame.png\");\n    return 1;\n"
                                       "  } catch (const orbvp::ImageError& e) {\n    std::printf(\"%s\\n\", "
                                       "e.what());\n  }\n"
                                       "  orbvp::GrayImage img(320, 240, 20);\n"
                                       "  for (int y = 40; y < 200; ++y) for (int x = 40; x < 280; ++x)\n"
                                       "    if ((x / 40 + y / 40) % 2) img.at(x, y) = 220;\n"
                                       "  const orbvp::ExtractResult r = orb.extract(img);\n"
                                       "  std::printf(\"%d\\n\", r.total_features());\n"
                                       "  orbvp::sw::LinuxMmioBus board({}, {});  // the real-chip HAL links without "
                                       "SystemC too\n"
                                       "  return r.total_features() > 0 && board.now_seconds() > 0 ? 0 : 1;\n}\n";
    const fs::path build = build_against_prefix(src, "model_consumer_build");
    const CliRun r = run_program((build / "model_consumer").string(), "", scratch());
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(r.out.find("640x480") != std::string::npos, r.output());
    BOOST_TEST(r.out.find("no_such_frame.png") != std::string::npos, r.output());
}

// SystemC missing (pkg-config pointed at an empty folder, no SystemCLanguage package): the
// platform component is reported not found, with its reason, and the model is still there.
BOOST_AUTO_TEST_CASE(platform_component_not_found_without_systemc) {
    install_once();
    const fs::path src = scratch().dir / "optional_platform", none = scratch().dir / "no_pkgconfig";
    fs::create_directories(src);
    fs::create_directories(none);
    std::ofstream(src / "CMakeLists.txt")
        << "cmake_minimum_required(VERSION 3.25)\nproject(optional_platform CXX)\n"
           "find_package(orbvp 0.1 REQUIRED COMPONENTS model OPTIONAL_COMPONENTS platform)\n"
           "if(orbvp_platform_FOUND OR TARGET orbvp::platform OR NOT TARGET orbvp::model)\n"
           "  message(FATAL_ERROR \"platform found without SystemC\")\nendif()\n"
           "message(STATUS \"orbvp platform: ${orbvp_platform_NOT_FOUND_MESSAGE}\")\n";
    const CliRun r = run_program(ORBVP_CMAKE,
                                 "-S " + q(src) + " -B " + q(scratch().dir / "optional_platform_build") +
                                     " -DCMAKE_PREFIX_PATH=" + q(prefix()) + " -DSystemCLanguage_DIR=" + q(none),
                                 scratch(), "", "env PKG_CONFIG_LIBDIR=" + q(none) + " ");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    BOOST_TEST(r.out.find("orbvp platform: orbvp's platform component needs orbvp::systemc") != std::string::npos,
               r.out);
    // Asked for as REQUIRED, the same missing SystemC fails the configure with that reason.
    std::ofstream(src / "CMakeLists.txt") << "cmake_minimum_required(VERSION 3.25)\nproject(needs_platform CXX)\n"
                                             "find_package(orbvp 0.1 REQUIRED COMPONENTS platform)\n";
    const CliRun needed = run_program(ORBVP_CMAKE,
                                      "-S " + q(src) + " -B " + q(scratch().dir / "needs_platform_build") +
                                          " -DCMAKE_PREFIX_PATH=" + q(prefix()) + " -DSystemCLanguage_DIR=" + q(none),
                                      scratch(), "", "env PKG_CONFIG_LIBDIR=" + q(none) + " ");
    BOOST_TEST(needed.code != 0);
    BOOST_TEST(needed.output().find("orbvp::systemc") != std::string::npos, needed.output());
}

BOOST_AUTO_TEST_CASE(add_subdirectory_works) {
    const fs::path src = scratch().dir / "parent";
    fs::create_directories(src);
    std::ofstream(src / "CMakeLists.txt") << "cmake_minimum_required(VERSION 3.25)\nproject(parent CXX)\n"
                                             "set(CMAKE_CXX_STANDARD 17)\n"
                                             "add_subdirectory("
                                          << "\"" ORBVP_SOURCE_DIR "\""
                                          << " orbvp)\n"
                                             "if(TARGET test_golden OR TARGET synth OR ORBVP_RTL OR "
                                             "NOT TARGET orbvp::platform)\n"
                                             "  message(FATAL_ERROR \"orbvp's targets are not those of a "
                                             "subproject\")\nendif()\n"
                                             "add_executable(parent main.cpp)\n"
                                             "target_link_libraries(parent PRIVATE orbvp::model)\n";
    std::ofstream(src / "main.cpp") << "#include \"modules/feature_extractor/orb_extractor.hpp\"\n"
                                       "int main() { return "
                                       "orbvp::OrbExtractor(orbvp::OrbConfig{}).config().pyramid_levels > "
                                       "0 ? 0 : 1; }\n";
    const fs::path build = scratch().dir / "parent_build";
    cmake("-S " + q(src) + " -B " + q(build) + " " ORBVP_CONFIGURE_ARGS);
    cmake("--build " + q(build) + " -j2 --target parent");
    BOOST_TEST(run_program((build / "parent").string(), "", scratch()).code == 0);
}

// Relocatable: the installed prefix moved elsewhere still finds its data beside its program (not
// in this source tree, which the build tree's programs fall back to), and ORBVP_DATA_DIR, when
// set, is the only place looked at. Last: the prefix is moved back only at the end.
BOOST_AUTO_TEST_CASE(a_moved_install_finds_its_data) {
    install_once();
    const fs::path moved = scratch().dir / "moved_prefix", out = scratch().dir / "moved_out",
                   cwd = scratch().dir / "cwd";
    fs::create_directories(cwd);
    fs::rename(prefix(), moved);
    const auto tech_file = [&](const std::string& wrapper, const fs::path& program) {
        fs::remove_all(out);
        const CliRun r =
            run_program(program.string(), "run " + q(moved / "share/orbvp/scenarios/default.yaml") + " -q -o " + q(out),
                        scratch(), cwd.string(), wrapper);
        BOOST_TEST_REQUIRE(r.code == 0, r.output());
        return nlohmann::json::parse(slurp(out / "report.json"))["technology"]["file"].get<std::string>();
    };
    const std::string share = (moved / "share/orbvp/").string();
    BOOST_TEST(tech_file("", moved / "bin/orbvp").rfind(share, 0) == 0);
    // The build tree's program, pointed at the moved install's data.
    const std::string build_orbvp = (fs::path(ORBVP_BUILD_DIR) / "platform/orbvp").string();
    BOOST_TEST(tech_file("env ORBVP_DATA_DIR=" + q(moved / "share/orbvp") + " ", build_orbvp).rfind(share, 0) == 0);
    // Nothing where ORBVP_DATA_DIR points: refused, naming it, rather than found elsewhere.
    const fs::path nowhere = scratch().dir / "no_data";
    const CliRun r = run_program((moved / "bin/orbvp").string(),
                                 "run " + q(moved / "share/orbvp/scenarios/default.yaml") + " -q -o " + q(out),
                                 scratch(), cwd.string(), "env ORBVP_DATA_DIR=" + q(nowhere) + " ");
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find("ORBVP_DATA_DIR is " + nowhere.string()) != std::string::npos, r.err);
    fs::rename(moved, prefix());
}
