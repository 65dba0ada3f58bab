// `facedrive demo`, `animate` and `eval` end to end, including bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <facedrive/capture/mocap_csv.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/runtime/deformation_method.h>
#include "cli/cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliAnimate : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("animate_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        const auto run = runFacedrive("demo --quiet --frames 12 --out " + dir);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        out = dir + "/out.pc2";
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string replace(std::string text, const std::string& from, const std::string& to) {
        text.replace(text.find(from), from.size(), to);
        return text;
    }
    /// The capture with the first marker's sample (ForeHead_M) emptied in data row `frame`.
    std::string withGap(const std::string& csv, int frame) {
        size_t start = csv.find('\n') + 1;
        for (int k = 0; k < frame; ++k) start = csv.find('\n', start) + 1;
        const size_t end = csv.find('\n', start);
        const std::string row = csv.substr(start, end - start);
        size_t x = row.find(',', row.find(',') + 1) + 1;  // after frame,time_s,
        size_t after = x;
        for (int c = 0; c < 3; ++c) after = row.find(',', after) + 1;
        return csv.substr(0, start) + row.substr(0, x) + ",,," + row.substr(after) + csv.substr(end);
    }
    std::string dir, out;
};

TEST_F(CliAnimate, ItsReportSaysOnlyWhatRan) {
    // The demo face is solved whole: no simplified copy was made, so none is reported.
    const auto run = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --out " + out);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("precompute: geodesics"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("simplified copy"), std::string::npos) << run.output;
}

TEST_F(CliAnimate, DemoOutputLoadsBack) {
    auto mesh = readObj(dir + "/face.obj");
    ASSERT_TRUE(mesh.ok());
    auto cache = readPointCache(dir + "/demo.pc2");
    ASSERT_TRUE(cache.ok()) << cache.error().message;
    EXPECT_EQ(cache->pointCount, mesh->mesh.vertexCount());
    EXPECT_EQ(cache->samples.size(), 12u);
    EXPECT_TRUE(fs::exists(dir + "/frames/frame_0011.obj"));  // the same animation as OBJ frames
    // The built-in performance is known in target space: stabilisation plus retargeting must recover it.
    const std::string report = readText(dir + "/report.txt");
    const size_t at = report.find("largest feature error ");
    ASSERT_NE(at, std::string::npos) << report;
    EXPECT_LT(std::stod(report.substr(at + 22)), 1e-6) << report;
}

TEST_F(CliAnimate, AnimateReproducesTheDemoFromItsFiles) {
    // The demo's plan: its cleaning only reports.
    const auto run = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --clean report --out " + out);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    auto mine = readPointCache(out), demo = readPointCache(dir + "/demo.pc2");
    ASSERT_TRUE(mine.ok() && demo.ok());
    ASSERT_EQ(mine->samples.size(), demo->samples.size());
    float worst = 0;
    for (size_t k = 0; k < mine->samples.size(); ++k)
        for (size_t i = 0; i < mine->samples[k].size(); ++i) worst = std::max(worst, std::abs(mine->samples[k][i] - demo->samples[k][i]));
    EXPECT_LT(worst, 1e-5);  // face.obj and capture.csv round-trip doubles exactly
}

TEST_F(CliAnimate, EvalOfACacheAgainstItselfIsPerfectForItsMethod) {
    // Truth = the demo's own output (the default method): it must score 0, the others not.
    const auto run =
        runFacedrive("eval --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --retarget spatial --clean report --truth " + dir + "/demo.pc2 --json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("{\"method\":\"hybrid\",\"alpha\":0.5,\"frames\":12"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("{\"method\":\"biharmonic\",\"alpha\":null,\"frames\":12"), std::string::npos) << run.output;
    const auto unexplained = [&](const std::string& method) {
        const size_t at = run.output.find("\"unexplained_motion\":", run.output.find("\"method\":\"" + method + "\""));
        return std::stod(run.output.substr(at + 21));
    };
    EXPECT_LT(unexplained(methodName(kDefaultMethod)), 1e-5) << run.output;
    for (const char* other : {"hybrid", "rbf"}) EXPECT_GT(unexplained(other), 1e-3) << other << "\n" << run.output;
}

TEST_F(CliAnimate, VulkanBackendWritesTheSameCacheAsCpu) {
    const auto devices = runFacedrive("info --vulkan");
    const char* ci = std::getenv("CI");
    if ((devices.exitCode != 0 || devices.output.find("no Vulkan devices") != std::string::npos) && !(ci && std::string(ci) == "true"))
        GTEST_SKIP() << "no Vulkan device: " << devices.output;
    for (const char* method : {"hybrid", "grbf", "biharmonic"}) {
        const std::string common = "animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --method " + method + " --out ";
        const auto cpu = runFacedrive(common + dir + "/cpu.pc2 --backend cpu");
        const auto gpu = runFacedrive(common + dir + "/gpu.pc2 --backend vulkan");
        ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
        ASSERT_EQ(gpu.exitCode, 0) << gpu.output;
        EXPECT_NE(gpu.output.find("vulkan: "), std::string::npos) << gpu.output;
        auto a = readPointCache(dir + "/cpu.pc2"), b = readPointCache(dir + "/gpu.pc2");
        ASSERT_TRUE(a.ok() && b.ok());
        ASSERT_EQ(a->samples.size(), b->samples.size());
        auto mesh = readObj(dir + "/face.obj");
        const double tolerance = 1e-5 * boundingBoxDiagonal(mesh->mesh.vertices);
        for (size_t k = 0; k < a->samples.size(); ++k)
            for (size_t i = 0; i < a->samples[k].size(); ++i)
                ASSERT_NEAR(a->samples[k][i], b->samples[k][i], tolerance) << method << " frame " << k << " vertex " << i / 3;
    }
}

TEST_F(CliAnimate, RigCommandMakesARigThatAnimates) {
    // The demo's capture onto the demo's face, aligned by three landmarks.
    const std::string rigPath = dir + "/made.json";
    auto demoRig = readText(dir + "/rig.json");
    auto vertexOf = [&](const std::string& name) {
        const size_t at = demoRig.find("\"" + name + "\": ");
        return std::stoi(demoRig.substr(at + name.size() + 4));
    };
    const std::string landmarks = "ForeHead_M:" + std::to_string(vertexOf("ForeHead_M")) + ",Chin_M:" + std::to_string(vertexOf("Chin_M")) +
                                  ",Cheek_L:" + std::to_string(vertexOf("Cheek_L"));
    const auto made = runFacedrive("rig --mesh " + dir + "/face.obj --mocap " + dir + "/capture.csv --out " + rigPath + " --landmarks " + landmarks +
                                   " --stabilize ForeHead_M,ForeHead_L,ForeHead_R,Temple_L,Temple_R,NoseTop");
    ASSERT_EQ(made.exitCode, 0) << made.output;
    EXPECT_NE(made.output.find("Chin_M" + std::string(19, ' ') + "vertex "), std::string::npos) << made.output;
    const std::string rig = readText(rigPath);
    EXPECT_NE(rig.find("\"mesh\": \"face.obj\""), std::string::npos) << rig;  // relative to the rig file
    EXPECT_NE(rig.find("\"Chin_M\": " + std::to_string(vertexOf("Chin_M"))), std::string::npos) << rig;
    const auto run = runFacedrive("animate --rig " + rigPath + " --mocap " + dir + "/capture.csv --out " + out);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto twin = runFacedrive("rig --mesh " + dir + "/face.obj --mocap " + dir + "/capture.csv --out " + rigPath + " --landmarks Nope:1,A:2,B:3");
    EXPECT_EQ(twin.exitCode, 1);
    EXPECT_NE(twin.output.find("--landmarks: no marker 'Nope'"), std::string::npos) << twin.output;
}

TEST_F(CliAnimate, LabelMapResamplingObjFramesAndJson) {
    // Rename one marker in the capture and map it back; 12 frames at 30 Hz become 23 at 60 Hz.
    std::string csv = readText(dir + "/capture.csv");
    for (const char* axis : {"X", "Y", "Z"}) csv = replace(csv, std::string("Chin_M_") + axis, std::string("C7_") + axis);
    writeText(dir + "/renamed.csv", csv);
    writeText(dir + "/map.json", R"({"C7": "Chin_M"})");
    const auto run = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/renamed.csv --label-map " + dir +
                                  "/map.json --fps 60 --smooth 1 --json --out " + dir + "/seq");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("\"frames\":23"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("\"rate_hz\":60"), std::string::npos) << run.output;
    EXPECT_TRUE(fs::exists(dir + "/seq/frame_0022.obj"));
    EXPECT_FALSE(fs::exists(dir + "/seq/frame_0023.obj"));
    const auto again =
        runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/renamed.csv --label-map " + dir + "/map.json --out " + dir + "/seq");
    EXPECT_EQ(again.exitCode, 1);
    EXPECT_NE(again.output.find("exists and is not an empty folder"), std::string::npos) << again.output;
}

TEST_F(CliAnimate, ShortGapsAreFilled) {
    // Gaps alone: squeezed into 12 frames, the demo's blinks are spikes to the cleaner.
    writeText(dir + "/gap.csv", withGap(withGap(readText(dir + "/capture.csv"), 4), 5));
    const auto run = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/gap.csv --clean none --out " + out);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("2 samples filled in short gaps, 0 left missing"), std::string::npos) << run.output;
    // With --max-gap 1 the two-frame gap stays missing: the feature sits out those frames.
    const auto strict = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/gap.csv --clean none --max-gap 1 --out " + out);
    ASSERT_EQ(strict.exitCode, 0) << strict.output;
    EXPECT_NE(strict.output.find("0 samples filled in short gaps, 2 left missing"), std::string::npos) << strict.output;
    EXPECT_NE(strict.output.find("warning: 2 missing samples"), std::string::npos) << strict.output;
}

struct BadAnimate {
    const char* name;
    const char* message;
};

class CliAnimateRejects : public CliAnimate, public ::testing::WithParamInterface<BadAnimate> {
protected:
    // Breaks the demo's rig or capture as the case says; returns the arguments.
    std::string breakInputs(const std::string& name) {
        const std::string rig = readText(dir + "/rig.json"), csv = readText(dir + "/capture.csv");
        std::string rigPath = dir + "/rig.json", csvPath = dir + "/capture.csv";
        const size_t row2 = csv.find('\n', csv.find('\n') + 1) + 1;  // start of the second frame
        if (name == "rig_syntax") writeText(rigPath, replace(rig, "\"features\"", "\"features\" ::"));
        if (name == "rig_index") writeText(rigPath, replace(rig, "\"ForeHead_M\": ", "\"ForeHead_M\": 99999"));
        if (name == "label_missing") {
            std::string renamed = csv;
            for (const char* axis : {"X", "Y", "Z"}) renamed = replace(renamed, std::string("Chin_M_") + axis, std::string("Chin_") + axis);
            writeText(csvPath, renamed);
        }
        if (name == "csv_text") writeText(csvPath, csv.substr(0, row2) + replace(csv.substr(row2), ",", ",oops"));
        if (name == "csv_inf") {  // the second frame's time_s becomes inf
            const size_t first = csv.find(',', row2), second = csv.find(',', first + 1);
            writeText(csvPath, csv.substr(0, first + 1) + "inf" + csv.substr(second));
        }
        if (name == "csv_no_frames") writeText(csvPath, csv.substr(0, csv.find('\n') + 1));
        if (name == "csv_gap_neutral") writeText(csvPath, withGap(csv, 0));
        if (name == "rig_missing_file") rigPath = dir + "/none.json";
        return "animate --rig " + rigPath + " --mocap " + csvPath + " --out " + out;
    }
};

TEST_P(CliAnimateRejects, WithMessageAndNoOutput) {
    const auto run = runFacedrive(breakInputs(GetParam().name));
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find(GetParam().message), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& entry : fs::directory_iterator(dir)) EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

INSTANTIATE_TEST_SUITE_P(BadInput, CliAnimateRejects,
                         ::testing::Values(BadAnimate{"rig_syntax", "rig.json:4: invalid JSON"}, BadAnimate{"rig_index", "feature 'ForeHead_M': vertex 99999"},
                                           BadAnimate{"label_missing", "capture.csv: no marker labelled 'Chin_M' (a feature of the rig)"},
                                           BadAnimate{"csv_text", "capture.csv:3: column 'time_s': 'oops"},
                                           BadAnimate{"csv_inf", "capture.csv:3: column 'time_s': infinite value"},
                                           BadAnimate{"csv_no_frames", "capture.csv:1: header but no frames"},
                                           BadAnimate{"csv_gap_neutral", "capture.csv: marker 'ForeHead_M' is missing in the neutral frame 0"},
                                           BadAnimate{"rig_missing_file", "none.json: cannot open for reading"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fd::test
