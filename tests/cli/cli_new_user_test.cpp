// The path a new user takes: a lab capture (C3D, millimetres, Z up, a headband, gaps, the
// head moving) onto a head with seams, with no landmarks and no stabilisation list:
// `facedrive rig` then `facedrive animate`, against the same capture rigged by hand.
#include <gtest/gtest.h>

#include <facedrive/precompute/rig.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <facedrive/capture/mocap_csv.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_params.h>
#include "cli/cli_runner.h"
#include "support/c3d_writer.h"
#include "support/lab_capture.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliNewUser : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("new_user_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        face = toolkit::makeDemoFace(40);
        seamed = cutAlongSeam(face.mesh, copyOf);
        writeText(dir + "/head.obj", formatObj(seamed.vertices, seamed.triangles));
        capture = makeLabCapture(face, 200, 0.03, truth);  // 2 s at 100 Hz
        C3dSpec spec;
        spec.floats = true;
        spec.labelWidth = 16;
        spec.labels = capture.labels;
        spec.points = capture.markerCount();
        for (int k = 0; k < capture.frameCount(); ++k) {
            std::vector<float> frame;
            for (int m = 0; m < capture.markerCount(); ++m) {
                const bool missing = capture.missing(k, m);
                for (int c = 0; c < 3; ++c) frame.push_back(missing ? 0.0f : static_cast<float>(capture.positions(k, 3 * m + c)));
                frame.push_back(missing ? -1.0f : 0.0f);
            }
            spec.frames.push_back(frame);
        }
        writeText(dir + "/lab.c3d", C3dWriter(spec).bytes());
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string dir;
    toolkit::DemoFace face;
    std::vector<int> copyOf;
    Mesh seamed;
    LabCaptureTruth truth;
    MarkerSet capture;
};

TEST_F(CliNewUser, RigAndAnimateWithoutLandmarksOrStabilizationEqualTheHandMadeRig) {
    const auto made = runFacedrive("rig --mesh " + dir + "/head.obj --mocap " + dir + "/lab.c3d --out " + dir + "/rig.json");
    ASSERT_EQ(made.exitCode, 0) << made.output;
    EXPECT_NE(made.output.find("off the skin"), std::string::npos) << made.output;  // the band
    EXPECT_NE(made.output.find("found: distances constant"), std::string::npos) << made.output;
    const std::string rig = readText(dir + "/rig.json");
    for (const auto& band : truth.band) {
        EXPECT_EQ(rig.find("\"" + band + "\": "), std::string::npos) << band << " became a feature";  // not a feature
        EXPECT_NE(rig.find("\"" + band + "\""), std::string::npos) << band << " is not in the stabilisation list";
    }
    // Every feature on its own vertex or that vertex's seam twin.
    const int nv = face.mesh.vertexCount();
    for (const auto& f : face.features) {
        const size_t at = rig.find("\"" + f.name + "\": ");
        ASSERT_NE(at, std::string::npos) << f.name;
        const int v = std::stoi(rig.substr(at + f.name.size() + 4));
        EXPECT_EQ(v < nv ? v : copyOf[v - nv], f.vertex) << f.name;
    }

    // The same capture rigged by hand: the true vertices, stabilised on the band.
    std::string hand = "{\"mesh\": \"head.obj\", \"units\": \"cm\", \"features\": {";
    for (size_t i = 0; i < face.features.size(); ++i) hand += (i ? ", \"" : "\"") + face.features[i].name + "\": " + std::to_string(face.features[i].vertex);
    hand += "}, \"stabilize\": [\"Band_L\", \"Band_ML\", \"Band_MR\", \"Band_R\"]}";
    writeText(dir + "/hand.json", hand);

    const auto automatic = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/lab.c3d --out " + dir + "/auto.pc2");
    ASSERT_EQ(automatic.exitCode, 0) << automatic.output;
    EXPECT_EQ(automatic.output.find("implausible"), std::string::npos) << automatic.output;
    const auto byHand = runFacedrive("animate --rig " + dir + "/hand.json --mocap " + dir + "/lab.c3d --out " + dir + "/hand.pc2");
    ASSERT_EQ(byHand.exitCode, 0) << byHand.output;
    auto a = readPointCache(dir + "/auto.pc2"), b = readPointCache(dir + "/hand.pc2");
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a->samples.size(), static_cast<size_t>(capture.frameCount()));
    ASSERT_EQ(b->samples.size(), a->samples.size());

    // The truth: the performance in the head's own frame, through the same deformation.
    const RigRuntime truthRig = std::move(Rig::build(seamed, face.features).value().runtime);
    std::vector<float> expected(3 * static_cast<size_t>(seamed.vertexCount()));
    double autoError = 0, handError = 0, motion = 0;
    for (int k = 0; k < capture.frameCount(); ++k) {
        const Eigen::MatrixX3d target = truthRig.featureRest + toolkit::demoFeatureMotion(face, k / double(capture.frameCount() - 1));
        evaluateOnCpu(truthRig.tables, *prepareFrame(truthRig, target, kDefaultMethod, 0.5), expected.data());
        for (size_t i = 0; i < expected.size(); ++i) {
            autoError = std::max(autoError, std::abs(double(a->samples[k][i]) - expected[i]));
            handError = std::max(handError, std::abs(double(b->samples[k][i]) - expected[i]));
            motion = std::max(motion, std::abs(double(expected[i]) - truthRig.tables.restPositions[i]));
        }
    }
    std::printf("  largest error against the truth: automatic rig %.4f cm, hand-made rig %.4f cm (motion up to %.2f cm)\n", autoError, handError, motion);
    // Exact without gaps (measured: 0 and 3e-4 cm); with 3% of the samples missing, the
    // Hermite gap filling leaves 0.036 mm (automatic: 17 stabilisers) and 0.077 mm (the
    // hand-made rig's 4 band markers).
    EXPECT_LT(autoError, 0.01);
    EXPECT_LE(autoError, handError + 1e-3);
    EXPECT_GT(motion, 0.5);  // the jaw opens
}

TEST_F(CliNewUser, RandomPointsAreRefusedWithAdvice) {
    MarkerSet random;
    random.positions = 10.0 * Eigen::MatrixXd::Random(1, 3 * 30);  // in a 20 cm cube
    for (int m = 0; m < 30; ++m) random.labels.push_back("P" + std::to_string(m));
    writeText(dir + "/random.csv", formatMocapCsv(random));
    const auto run = runFacedrive("rig --mesh " + dir + "/head.obj --mocap " + dir + "/random.csv --out " + dir + "/random.json");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("do not fit the mesh"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("--landmarks"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir + "/random.json"));
}

TEST_F(CliNewUser, ASpikeIsCleanedAndWithoutCleaningStrictRefusesIt) {
    // A marker that leaps 20 cm in one frame: cleaning leaves it out (and says so); without
    // cleaning, a warning, and an error under --strict.
    MarkerSet broken = capture;
    broken.positions.block<1, 3>(30, 0) += Eigen::RowVector3d(200.0, 0.0, 0.0);
    std::string hand = "{\"mesh\": \"head.obj\", \"units\": \"cm\", \"features\": {";
    for (size_t i = 0; i < face.features.size(); ++i) hand += (i ? ", \"" : "\"") + face.features[i].name + "\": " + std::to_string(face.features[i].vertex);
    hand += "}, \"stabilize\": [\"Band_L\", \"Band_ML\", \"Band_MR\", \"Band_R\"]}";
    writeText(dir + "/hand.json", hand);
    writeText(dir + "/broken.csv", formatMocapCsv(broken));
    const auto cleaned =
        runFacedrive("animate --rig " + dir + "/hand.json --mocap " + dir + "/broken.csv --mocap-units mm --strict --json --out " + dir + "/cleaned.pc2");
    ASSERT_EQ(cleaned.exitCode, 0) << cleaned.output;
    EXPECT_NE(cleaned.output.find("cleaned: 1 spike(s) or fault(s) (1 samples)"), std::string::npos) << cleaned.output;
    EXPECT_NE(cleaned.output.find("'ForeHead_M' frame 30"), std::string::npos) << cleaned.output;
    const auto summary = nlohmann::json::parse(cleaned.output.substr(cleaned.output.find('{')));
    EXPECT_EQ(summary["marker_jumps"], 0);
    EXPECT_EQ(summary["implausible_frames"], 0);
    EXPECT_EQ(summary["cleaning"]["rejected_samples"], 1);
    EXPECT_EQ(summary["cleaning"]["markers"][0]["label"], "ForeHead_M");
    EXPECT_EQ(summary["cleaning"]["markers"][0]["rejected"], nlohmann::json::parse("[[30,30]]"));

    const auto warned =
        runFacedrive("animate --rig " + dir + "/hand.json --mocap " + dir + "/broken.csv --mocap-units mm --clean none --out " + dir + "/warned.pc2");
    ASSERT_EQ(warned.exitCode, 0) << warned.output;
    EXPECT_NE(warned.output.find("marker jump(s)"), std::string::npos) << warned.output;
    EXPECT_NE(warned.output.find("at frame 30"), std::string::npos) << warned.output;
    EXPECT_NE(warned.output.find("implausible frame(s)"), std::string::npos) << warned.output;
    const auto strict =
        runFacedrive("animate --rig " + dir + "/hand.json --mocap " + dir + "/broken.csv --mocap-units mm --clean none --strict --out " + dir + "/strict.pc2");
    EXPECT_EQ(strict.exitCode, 1) << strict.output;
    EXPECT_NE(strict.output.find("--strict"), std::string::npos) << strict.output;
    EXPECT_FALSE(fs::exists(dir + "/strict.pc2"));
}

}  // namespace
}  // namespace fd::test
