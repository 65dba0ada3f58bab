// Blendshapes end to end from the command line: a basis given to `rig` (an OBJ folder),
// animate's default method on it, the weights as CSV and in a .glb holding the face's own
// morph targets (validator clean, read back), a glTF as gltfpack writes it as the mesh of
// a rig, and the error of a blendshape method on a rig without a basis.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include <facedrive/io/point_cache.h>
#include <facedrive/io/weight_tracks.h>
#include "cli/cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;
constexpr int kFrames = 40;

class CliBlendshapes : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("blendshapes_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        ASSERT_EQ(runFacedrive("demo --quiet --frames " + std::to_string(kFrames) + " --out " + dir).exitCode, 0);
        ASSERT_EQ(makePoseBasis(dir), "");
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string dir;
};

TEST_F(CliBlendshapes, RigTakesABasisAndAnimateWritesItsWeightsAndOwnTargets) {
    const auto rig =
        runFacedrive("rig --mesh " + dir + "/face.obj --mocap " + dir + "/capture.csv --blendshapes " + dir + "/shapes --out " + dir + "/rig_shapes.json");
    ASSERT_EQ(rig.exitCode, 0) << rig.output;
    EXPECT_NE(rig.output.find("blendshapes: 4 from"), std::string::npos) << rig.output;
    EXPECT_EQ(nlohmann::json::parse(readText(dir + "/rig_shapes.json"))["blendshapes"], "shapes");  // beside the rig file: relative

    const auto animate = runFacedrive("animate --rig " + dir + "/rig_shapes.json --mocap " + dir + "/capture.csv --out " + dir + "/face.glb --weights-out " +
                                      dir + "/weights.csv");
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    EXPECT_NE(animate.output.find("method blendshapes"), std::string::npos) << animate.output;  // the default where the rig has a basis
    EXPECT_NE(animate.output.find("the face's 4 own shapes"), std::string::npos) << animate.output;
    expectValidGltf(dir + "/face.glb");
    auto csv = readWeightTrack(dir + "/weights.csv");
    ASSERT_TRUE(csv.ok()) << csv.error().message;
    ASSERT_EQ(csv->names, std::vector<std::string>(std::begin(kPoseShapes), std::end(kPoseShapes)));
    ASSERT_EQ(csv->weights.rows(), kFrames);
    ASSERT_EQ(csv->times.size(), static_cast<size_t>(kFrames));
    EXPECT_NEAR(csv->times[1], 1.0 / 30, 1e-6);  // the capture's time base
    EXPECT_GT(csv->weights.maxCoeff(), 0.1);     // the performance calls for its poses
    // The .glb plays the same weights on its first four targets, named as the basis.
    auto glb = readWeightTrack(dir + "/face.glb");
    ASSERT_TRUE(glb.ok()) << glb.error().message;
    ASSERT_GE(glb->names.size(), 4u);
    for (int s = 0; s < 4; ++s) {
        EXPECT_EQ(glb->names[s], kPoseShapes[s]);
        for (int k = 0; k < kFrames; ++k) EXPECT_NEAR(glb->weights(k, s), csv->weights(k, s), 1e-5) << "frame " << k;  // the CSV's 6 digits
    }
}

// A glTF written by gltfpack (EXT_meshopt_compression, KHR_mesh_quantization) is a mesh
// with morph targets: `rig --mesh` takes its targets as the basis, and animate runs on it.
TEST_F(CliBlendshapes, AGlbPackedByGltfpackIsARigsMeshAndBasis) {
    if (runCommand("command -v gltfpack").exitCode != 0)
        GTEST_SKIP() << "gltfpack is not installed (apt package gltfpack; scripts/install_deps.sh tests installs it)";
    nlohmann::json rigFile = nlohmann::json::parse(readText(dir + "/rig.json"));
    rigFile["blendshapes"] = "shapes";
    writeText(dir + "/rig_shapes.json", rigFile.dump());
    ASSERT_EQ(
        runFacedrive("animate --rig " + dir + "/rig_shapes.json --mocap " + dir + "/capture.csv --method blendshapes-only --out " + dir + "/own.glb --quiet")
            .exitCode,
        0);
    const auto pack = runCommand("gltfpack -i " + dir + "/own.glb -o " + dir + "/packed.glb -c");
    ASSERT_EQ(pack.exitCode, 0) << pack.output;
    const auto rig = runFacedrive("rig --mesh " + dir + "/packed.glb --mocap " + dir + "/capture.csv --out " + dir + "/rig_packed.json");
    ASSERT_EQ(rig.exitCode, 0) << rig.output;
    EXPECT_NE(rig.output.find("blendshapes: 4 from"), std::string::npos) << rig.output;  // blendshapes-only: no correctives
    EXPECT_NE(rig.output.find("units:      mesh m (inferred"), std::string::npos) << rig.output;
    const auto animate = runFacedrive("animate --rig " + dir + "/rig_packed.json --mocap " + dir + "/capture.csv --out " + dir + "/packed.pc2 --json --quiet");
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    EXPECT_EQ(nlohmann::json::parse(animate.output)["method"], "blendshapes");
    auto cache = readPointCache(dir + "/packed.pc2");
    ASSERT_TRUE(cache.ok());
    EXPECT_EQ(cache->samples.size(), static_cast<size_t>(kFrames));
}

TEST_F(CliBlendshapes, ABlendshapeMethodOnARigWithoutABasisSaysHowToGiveOne) {
    for (const char* method : {"blendshapes", "blendshapes-only"}) {
        const auto run = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --method " + method + " --out " + dir + "/none.pc2");
        EXPECT_EQ(run.exitCode, 1) << run.output;
        EXPECT_NE(run.output.find("--method: " + std::string(method) + " solves the face's own blendshapes, and this rig has none"), std::string::npos)
            << run.output;
        EXPECT_NE(run.output.find("rig --blendshapes"), std::string::npos) << run.output;
        EXPECT_FALSE(fs::exists(dir + "/none.pc2"));
    }
    const auto weights =
        runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --weights-out " + dir + "/w.csv --out " + dir + "/x.pc2");
    EXPECT_EQ(weights.exitCode, 1) << weights.output;
    EXPECT_FALSE(fs::exists(dir + "/w.csv"));
}

}  // namespace
}  // namespace fd::test
