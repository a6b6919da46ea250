// cpu.model=iss through the orbvp program: register access, the interrupt and WFI from small
// firmwares (firmware/), each fault of the ISS (an undefined instruction, a data abort, a bus
// error response, a runaway loop) ending the run with exit 2, the PC, the address and the
// console, and the bundled firmware (sw/ built for the ARM) equal to the task model on the
// default scenario's real frames, with and without the driver's faults (fault.*).
#define BOOST_TEST_MODULE test_iss
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <regex>

#include "tests/iss/iss_runs.hpp"

namespace fs = std::filesystem;
using orbvp::test::CliRun;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("iss");
    return t;
}

std::string firmware(const std::string& name) { return std::string(ORBVP_ISS_FIRMWARE) + "/" + name + ".elf"; }

CliRun run_firmware(const std::string& name, const std::string& sets = "") {
    return orbvp::test::run_program(ORBVP_BIN,
                                    "run scenarios/default.yaml -o " + (tmp() / name) +
                                        " --set cpu.model=iss --set cpu.firmware=" + firmware(name) + " " + sets,
                                    tmp());
}

std::string console(const std::string& name) { return orbvp::test::slurp(tmp().dir / name / "console.log"); }

// The task model on the default scenario, run once for the cases that compare with it.
const fs::path& task_default() {
    static const fs::path out = orbvp::test::run_ok(tmp(), "scenarios/default.yaml", "task", "");
    return out;
}

// A fault: exit 2, the fault named, the PC, and the console's last line; no OUTDIR.
void stops_with(const std::string& name, const std::string& what, const std::string& sets = "") {
    const CliRun r = run_firmware(name, sets);
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find(what) != std::string::npos, r.err);
    BOOST_TEST(std::regex_search(r.err, std::regex("at pc 0x[0-9a-f]{8}")), r.err);
    BOOST_TEST(r.err.find("console's last lines") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(tmp().dir / name / "report.json"));
}

}  // namespace

BOOST_AUTO_TEST_CASE(register_access_from_firmware) {
    const CliRun r = run_firmware("iss_registers");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    const std::string c = console("iss_registers");
    BOOST_TEST(c.find("id 4f524231 version 00010000\n") != std::string::npos, c);  // ID "ORB1", VERSION 1.0
    BOOST_TEST(c.find("frame_width 320\n") != std::string::npos, c);               // written, read back
    BOOST_TEST(c.find("camera_sequence ") != std::string::npos, c);
}

BOOST_AUTO_TEST_CASE(interrupt_and_wfi) {
    const CliRun r = run_firmware("iss_interrupt");
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    const std::string c = console("iss_interrupt");
    // Taken in IRQ mode (0x12) with I and A set, from SVC mode (0x13) with I clear.
    BOOST_TEST(c.find("irq taken 1: mode 12 i 1 a 1, interrupted mode 13 i 0\n") != std::string::npos, c);
    std::smatch m;
    // WFI until the camera's first frame: simulated time passes, hardly any instructions.
    BOOST_TEST_REQUIRE(std::regex_search(c, m, std::regex("wfi for the camera: ([0-9.]+) s, ([0-9]+) instructions")),
                       c);
    BOOST_TEST(std::stod(m[1]) > 1e-4);  // the camera delivers its first frame about 0.26 ms in
    BOOST_TEST(std::stoll(m[2]) < 1000);
    // A wait that only the timer ends: 2 ms of simulated time, no interrupt.
    BOOST_TEST_REQUIRE(
        std::regex_search(c, m, std::regex("timeout wait: interrupt 0, ([0-9.]+) s, ([0-9]+) instructions")), c);
    BOOST_TEST(std::stod(m[1]) >= 2e-3);
    BOOST_TEST(std::stod(m[1]) < 2.1e-3);
    BOOST_TEST(std::stoll(m[2]) < 1000);
}

BOOST_AUTO_TEST_CASE(undefined_instruction) { stops_with("iss_undefined", "an undefined instruction at pc"); }

BOOST_AUTO_TEST_CASE(data_abort) { stops_with("iss_data_abort", "a data abort (a read outside every mapped region)"); }

BOOST_AUTO_TEST_CASE(data_abort_names_the_address) {
    const CliRun r = run_firmware("iss_data_abort");
    BOOST_TEST(r.err.find("address 0x30000000") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("before the data abort") != std::string::npos, r.err);
}

BOOST_AUTO_TEST_CASE(bus_error_response) {
    stops_with("iss_bus_error", "a bus error response");
    BOOST_TEST(run_firmware("iss_bus_error").err.find("address 0x40000800") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(runaway_loop) {
    stops_with("iss_runaway", "a runaway loop", "--set cpu.runaway_instructions=1e6");
}

BOOST_AUTO_TEST_CASE(bad_firmware_refused_before_simulating) {
    const std::string junk = tmp() / "junk.elf";
    std::ofstream(junk) << std::string(256, 'x');
    const CliRun r = orbvp::test::run_program(
        ORBVP_BIN,
        "run scenarios/default.yaml -o " + (tmp() / "junk") + " --set cpu.model=iss --set cpu.firmware=" + junk, tmp());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.err.find("cpu.firmware") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("no ELF magic") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(tmp().dir / "junk"));
}

BOOST_AUTO_TEST_CASE(bundled_firmware_equals_task_model) {
    const std::string sc = "scenarios/default.yaml";
    const fs::path iss = orbvp::test::run_ok(tmp(), sc, "fw", "--set cpu.model=iss");
    orbvp::test::same_frames(task_default(), iss);
    const std::string c = orbvp::test::slurp(iss / "console.log");
    BOOST_TEST(c.find("orbvp firmware: 8 frames of 640x480, 2 levels\n") != std::string::npos, c);
    BOOST_TEST(c.find("orbvp firmware: done, 0 frames skipped\n") != std::string::npos, c);
    // Deterministic: a second run gives the same report, host timings aside.
    const fs::path again = orbvp::test::run_ok(tmp(), sc, "fw_again", "--set cpu.model=iss");
    nlohmann::json a = orbvp::test::read_report(iss), b = orbvp::test::read_report(again);
    for (nlohmann::json* j : {&a, &b})
        for (const char* k : orbvp::test::host_timing_keys()) (*j)["summary"].erase(k);
    BOOST_TEST(a == b);
}

// driver.mode=per_level in the firmware: the features of the task model's per-level driver
// and of the firmware's command list, byte for byte; the core's instructions between the levels
// (the interrupt, STATUS, the next level's program and START) make the frame slower than the
// firmware's command list and than the task model's per-level driver, which charges only the
// bus accesses.
BOOST_AUTO_TEST_CASE(per_level_driver_in_the_firmware) {
    const std::string sc = "scenarios/default.yaml", two = " --set frames.count=2",
                      per_level = " --set driver.mode=per_level";
    const fs::path list = orbvp::test::run_ok(tmp(), sc, "fw_list2", "--set cpu.model=iss" + two);
    const fs::path fw = orbvp::test::run_ok(tmp(), sc, "fw_level", "--set cpu.model=iss" + per_level + two);
    const fs::path task = orbvp::test::run_ok(tmp(), sc, "task_level", per_level + two);
    const nlohmann::json l = orbvp::test::read_report(list), f = orbvp::test::read_report(fw),
                         t = orbvp::test::read_report(task);
    for (int i = 0; i < 2; ++i) {
        const std::string csv = "features/frame_000" + std::to_string(i) + ".csv";
        BOOST_TEST(orbvp::test::slurp(fw / csv) == orbvp::test::slurp(task / csv));
        BOOST_TEST(orbvp::test::slurp(fw / csv) == orbvp::test::slurp(list / csv));
        const auto latency = [i](const nlohmann::json& r) {
            return r.at("frames").at(i).at("latency_ms").get<double>();
        };
        BOOST_TEST(latency(f) > latency(l));
        BOOST_TEST(latency(f) > latency(t));
        const auto driver_cycles = [i](const nlohmann::json& r) {
            for (const auto& c : r.at("frames").at(i).at("commands"))
                if (c.at("command") == "DRIVER")
                    return c.at("end_cycle").get<double>() - c.at("start_cycle").get<double>();
            return 0.0;
        };
        BOOST_TEST(driver_cycles(f) > driver_cycles(t));
        BOOST_TEST(driver_cycles(t) > 0);
    }
}

// output.path=l2: the records are read from the core's L2 (ACP), not from DDR.
BOOST_AUTO_TEST_CASE(records_through_the_l2) {
    const std::string sc = "scenarios/default.yaml", l2 = "--set output.path=l2";
    orbvp::test::same_frames(orbvp::test::run_ok(tmp(), sc, "task_l2", l2),
                             orbvp::test::run_ok(tmp(), sc, "iss_l2", l2 + " --set cpu.model=iss"));
}

// Each fault of fault.* takes the same path in the firmware as in the task model: the same
// frame marked with the same status and registers, reset, and the other frames unchanged.
BOOST_AUTO_TEST_CASE(driver_faults_take_the_same_path) {
    const std::string sc = "scenarios/default.yaml";
    const std::string faults =
        "--set fault.dma_error_frame=2 --set fault.irq_drop_frame=4 "
        "--set fault.camera_overrun_frame=6";
    const fs::path task = orbvp::test::run_ok(tmp(), sc, "task_faults", faults);
    const fs::path iss = orbvp::test::run_ok(tmp(), sc, "iss_faults", faults + " --set cpu.model=iss");
    orbvp::test::same_frames(task, iss);
    const nlohmann::json rep = orbvp::test::read_report(iss);
    BOOST_TEST(rep["frames"][2]["status"] == "error");
    BOOST_TEST(rep["frames"][4]["status"] == "timeout");
    BOOST_TEST(rep["frames"][6]["status"] == "dropped");
}

// examples/custom_firmware: C against orbvp_regs.h, register by register; its frames reach
// report.json with the task model's counts.
BOOST_AUTO_TEST_CASE(custom_c_firmware_example) {
    const std::string sc = "scenarios/default.yaml";
    const fs::path out =
        orbvp::test::run_ok(tmp(), sc, "custom", "--set cpu.model=iss --set cpu.firmware=" ORBVP_CUSTOM_FIRMWARE);
    const nlohmann::json task = orbvp::test::read_report(task_default());
    const nlohmann::json mine = orbvp::test::read_report(out);
    BOOST_TEST_REQUIRE(mine["frames"].size() == 8u);
    for (int i = 0; i < 8; ++i) {
        BOOST_TEST(mine["frames"][i]["features_per_level"] == task["frames"][i]["features_per_level"]);
        BOOST_TEST(mine["frames"][i]["accelerator_cycles"] == task["frames"][i]["accelerator_cycles"]);
    }
    const std::string c = orbvp::test::slurp(out / "console.log");
    BOOST_TEST(c.find("custom firmware: 8 frames, 2 levels\n") != std::string::npos, c);
    BOOST_TEST(c.find("frame 7: status 0x2, ") != std::string::npos, c);
}
