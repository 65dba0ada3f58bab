// `facedrive transfer` and `rig --template` end to end: the demo face's four pose shapes
// carried onto the built-in face at another resolution, as a .glb the Khronos validator
// passes and Blender imports as named shape keys, and as the basis of a rig that animates
// with its shapes; a template without shapes refused with nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include <facedrive/io/blendshape_files.h>
#include <facedrive/io/mesh_file.h>
#include "cli/cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliTransfer : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("transfer_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        ASSERT_EQ(runFacedrive("demo --quiet --frames 40 --out " + dir).exitCode, 0);
        ASSERT_EQ(makePoseBasis(dir), "");
        // The head: the built-in face at about 11k vertices (another triangulation of it).
        ASSERT_EQ(runFacedrive("demo --quiet --frames 2 --vertices 11000 --out " + dir + "/head").exitCode, 0);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string dir;
};

TEST_F(CliTransfer, CarriesTheShapesOntoAnotherHeadAsAValidGlbAndARigsBasis) {
    const auto run = runFacedrive("transfer --template " + dir + "/face.obj --template-blendshapes " + dir + "/shapes --mesh " + dir + "/head/face.obj --out " +
                                  dir + "/head.glb");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("4 shapes of"), std::string::npos) << run.output;
    expectValidGltf(dir + "/head.glb");
    auto head = readMeshFile(dir + "/head/face.obj");
    ASSERT_TRUE(head.ok());
    auto shapes = readBlendshapes(dir + "/head.glb", *head);
    ASSERT_TRUE(shapes.ok()) << shapes.error().message;
    EXPECT_EQ(shapes->names, std::vector<std::string>(std::begin(kPoseShapes), std::end(kPoseShapes)));
    for (const auto& d : shapes->deltas) EXPECT_GT(d.rowwise().norm().maxCoeff(), 0.1);  // the poses move the face by centimetres

    if (runCommand("command -v blender").exitCode == 0) {
        const auto blender = runCommand("blender --background --factory-startup --python-exit-code 1 --python " FACEDRIVE_BLENDER_SCRIPT " -- " + dir +
                                        "/head.glb " + dir + "/blender.json 0 2>&1");
        ASSERT_EQ(blender.exitCode, 0) << blender.output;
        const std::vector<std::string> names = nlohmann::json::parse(readText(dir + "/blender.json"))["shape_key_names"];
        EXPECT_EQ(names, std::vector<std::string>(std::begin(kPoseShapes), std::end(kPoseShapes)));
    }

    // rig --template: the same transfer, beside the rig, as its basis; animate uses it.
    const auto rig =
        runFacedrive("rig --mesh " + dir + "/head/face.obj --mocap " + dir + "/capture.csv --template " + dir + "/head.glb --out " + dir + "/rig_t.json");
    ASSERT_EQ(rig.exitCode, 0) << rig.output;
    EXPECT_NE(rig.output.find("template:   4 shapes"), std::string::npos) << rig.output;
    EXPECT_TRUE(fs::exists(dir + "/rig_t.shapes.glb"));
    EXPECT_EQ(nlohmann::json::parse(readText(dir + "/rig_t.json"))["blendshapes"], "rig_t.shapes.glb");
    const auto animate = runFacedrive("animate --rig " + dir + "/rig_t.json --mocap " + dir + "/capture.csv --out " + dir + "/t.pc2");
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    EXPECT_NE(animate.output.find("method blendshapes"), std::string::npos) << animate.output;
}

TEST_F(CliTransfer, ATemplateWithoutShapesIsRefusedAndNothingWritten) {
    const auto run = runFacedrive("transfer --template " + dir + "/face.obj --mesh " + dir + "/head/face.obj --out " + dir + "/head.glb");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("face.obj"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir + "/head.glb"));
    const auto rig =
        runFacedrive("rig --mesh " + dir + "/head/face.obj --mocap " + dir + "/capture.csv --template " + dir + "/face.obj --out " + dir + "/r.json");
    EXPECT_EQ(rig.exitCode, 1) << rig.output;
    EXPECT_FALSE(fs::exists(dir + "/r.json"));
    EXPECT_FALSE(fs::exists(dir + "/r.shapes.glb"));
}

}  // namespace
}  // namespace fd::test
