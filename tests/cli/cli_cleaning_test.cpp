// Cleaning from the command line: `info` shows what a capture's faults are without
// animating, `convert --clean repair` writes the capture repaired, `animate` repairs by
// default and says what it did; bad values are refused.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include <facedrive/capture/mocap_csv.h>
#include <facedrive/capture/mocap_reader.h>
#include "cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliCleaning : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("cleaning_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        ASSERT_EQ(runFacedrive("demo --quiet --frames 120 --out " + dir).exitCode, 0);  // 4 s at 30 Hz: nothing to clean
        auto read = readMocap(dir + "/capture.csv");
        ASSERT_TRUE(read.ok());
        clean = *read;
        faulty = clean;
        a = faulty.markerIndex("Cheek_L"), b = faulty.markerIndex("CheekLow_L"), spiked = faulty.markerIndex("NoseTip");
        for (int k = 40; k < 60; ++k)  // a swap for 20 frames
            for (int c = 0; c < 3; ++c) std::swap(faulty.positions(k, 3 * a + c), faulty.positions(k, 3 * b + c));
        faulty.positions(90, 3 * spiked + 2) += 2.0;  // 2 cm for one frame
        writeText(dir + "/faulty.csv", formatMocapCsv(faulty));
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string dir;
    MarkerSet clean, faulty;
    int a = 0, b = 0, spiked = 0;
};

TEST_F(CliCleaning, InfoShowsTheFaultsWithoutAnimating) {
    const auto quiet = runFacedrive("info " + dir + "/capture.csv --mocap-units cm");
    ASSERT_EQ(quiet.exitCode, 0) << quiet.output;
    EXPECT_NE(quiet.output.find("cleaning:         0 spike(s) or fault(s) (0 samples), 0 swap(s)"), std::string::npos) << quiet.output;
    const auto run = runFacedrive("info " + dir + "/faulty.csv --mocap-units cm");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("1 spike(s) or fault(s) (1 samples), 1 swap(s)"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("swapped:        Cheek_L and CheekLow_L, frames 40-59"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("  NoseTip: 90\n"), std::string::npos) << run.output;
    const auto json = runFacedrive("info " + dir + "/faulty.csv --mocap-units cm --json");
    ASSERT_EQ(json.exitCode, 0) << json.output;
    const auto c = nlohmann::json::parse(json.output)["cleaning"];
    EXPECT_EQ(c["mode"], "report");
    EXPECT_EQ(c["rejected_samples"], 1);
    EXPECT_EQ(c["swaps"], 1);
    EXPECT_EQ(c["swap_spans"][0]["frames"], nlohmann::json::parse("[[40,59]]"));
    EXPECT_EQ(c["markers"][spiked]["rejected"], nlohmann::json::parse("[[90,90]]"));
    // A larger spike threshold lets the 2 cm spike through as a fault (it still comes back).
    const auto lenient = runFacedrive("info " + dir + "/faulty.csv --mocap-units cm --clean-spike 30 --clean-jump 30 --json");
    EXPECT_EQ(nlohmann::json::parse(lenient.output)["cleaning"]["rejected_samples"], 0) << lenient.output;
    // Units decide the thresholds: none known, nothing is looked for.
    const auto unitless = runFacedrive("info " + dir + "/faulty.csv --json");
    EXPECT_NE(unitless.output.find("\"read_in\":\"cm\""), std::string::npos) << unitless.output;  // inferred from its spread
}

TEST_F(CliCleaning, ConvertWritesTheRepairedCapture) {
    const auto run = runFacedrive("convert " + dir + "/faulty.csv " + dir + "/repaired.csv --clean repair --mocap-units cm");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("--clean: " + dir + "/faulty.csv: cleaned: 1 spike(s) or fault(s) (1 samples), 1 swap(s)"), std::string::npos) << run.output;
    auto repaired = readMocap(dir + "/repaired.csv");
    ASSERT_TRUE(repaired.ok());
    for (int k = 0; k < clean.frameCount(); ++k)
        for (int m = 0; m < clean.markerCount(); ++m) {
            if (m == spiked && k == 90) {
                EXPECT_TRUE(repaired->missing(k, m));
                continue;
            }
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(repaired->positions(k, 3 * m + c), clean.positions(k, 3 * m + c), 1e-5) << k << " " << m;
        }
    // By default convert converts: the faults stay.
    ASSERT_EQ(runFacedrive("convert " + dir + "/faulty.csv " + dir + "/as_is.csv").exitCode, 0);
    auto asIs = readMocap(dir + "/as_is.csv");
    ASSERT_TRUE(asIs.ok());
    EXPECT_NEAR(asIs->positions(90, 3 * spiked + 2), faulty.positions(90, 3 * spiked + 2), 1e-5);
}

TEST_F(CliCleaning, AnimateRepairsByDefaultAndSaysSo) {
    const auto run = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/faulty.csv --json --out " + dir + "/faulty.pc2");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("'Cheek_L' and 'CheekLow_L' swapped in frames 40-59; 'NoseTip' frame 90"), std::string::npos) << run.output;
    const auto s = nlohmann::json::parse(run.output.substr(run.output.find("{\"out\"")));
    EXPECT_EQ(s["cleaning"]["mode"], "repair");
    EXPECT_EQ(s["cleaning"]["swaps"], 1);
    EXPECT_EQ(s["marker_jumps"], 0);  // the guard rail sees the repaired take
    const auto none = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/faulty.csv --clean none --json --out " + dir + "/none.pc2");
    ASSERT_EQ(none.exitCode, 0) << none.output;
    EXPECT_GT(nlohmann::json::parse(none.output.substr(none.output.find("{\"out\"")))["marker_jumps"].get<int>(), 0) << none.output;
}

TEST_F(CliCleaning, BadValuesAreRefusedAndNothingIsWritten) {
    const auto mode = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/faulty.csv --clean fix --out " + dir + "/x.pc2");
    EXPECT_NE(mode.exitCode, 0);
    EXPECT_NE(mode.output.find("--clean"), std::string::npos) << mode.output;
    const auto spike = runFacedrive("info " + dir + "/faulty.csv --clean-spike -1");
    EXPECT_NE(spike.exitCode, 0);
    EXPECT_NE(spike.output.find("--clean-spike"), std::string::npos) << spike.output;
    // A capture of unknown units (two markers 3 units apart: no face) cannot be cleaned by
    // convert, and it says which option would tell.
    MarkerSet tiny;
    tiny.labels = {"A", "B", "C"};
    tiny.positions = Eigen::MatrixXd::Zero(4, 9);
    tiny.positions(0, 3) = 3.0;
    writeText(dir + "/tiny.csv", formatMocapCsv(tiny));
    const auto unitless = runFacedrive("convert " + dir + "/tiny.csv " + dir + "/tiny_out.csv --clean repair");
    EXPECT_EQ(unitless.exitCode, 1);
    EXPECT_NE(unitless.output.find("--mocap-units: " + dir + "/tiny.csv: cleaning needs the capture's units"), std::string::npos) << unitless.output;
    EXPECT_FALSE(fs::exists(dir + "/tiny_out.csv"));
    EXPECT_FALSE(fs::exists(dir + "/x.pc2"));
}

}  // namespace
}  // namespace fd::test
