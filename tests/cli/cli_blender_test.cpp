// The .glb in Blender (Debian's, background mode, its bundled glTF importer): the shape
// keys and their animation reproduce our frames at the same times. Skips where Blender is
// absent (scripts/install_deps.sh tests installs it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <facedrive/io/point_cache.h>
#include <facedrive/mesh/obj_reader.h>
#include "cli/cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

/// animate's .glb of the demo with `rig` imported by Blender: one key per frame at the
/// capture's times, and the vertices at some frames those of animate's PC2 within what
/// the export reported. Blender's report (import_glb.py) into `report`.
void expectBlenderPlaysOurFrames(const std::string& dir, const std::string& rig, nlohmann::json& report) {
    const std::string animate = "animate --rig " + dir + "/" + rig + " --mocap " + dir + "/capture.csv --out ";
    const auto glb = runFacedrive(animate + dir + "/face.glb");
    ASSERT_EQ(glb.exitCode, 0) << glb.output;
    ASSERT_EQ(runFacedrive(animate + dir + "/face.pc2 --quiet").exitCode, 0);
    // What the export says it leaves unexplained, e.g. "9.19e-05% of the motion unexplained".
    const size_t at = glb.output.find("% of the motion unexplained");
    ASSERT_NE(at, std::string::npos) << glb.output;
    const double reported = 0.01 * std::atof(glb.output.substr(glb.output.rfind(' ', at) + 1).c_str());

    const std::vector<int> samples = {0, 9, 10, 25, 39};
    std::string list;
    for (int k : samples) list += (list.empty() ? "" : ",") + std::to_string(k);
    const auto blender = runCommand("blender --background --factory-startup --python-exit-code 1 --python " FACEDRIVE_BLENDER_SCRIPT " -- " + dir +
                                    "/face.glb " + dir + "/blender.json " + list + " 2>&1");
    ASSERT_EQ(blender.exitCode, 0) << blender.output;
    report = nlohmann::json::parse(readText(dir + "/blender.json"));

    // Times: one key per frame, 1/30 s apart in the scene's frames.
    const double fps = report["fps"];
    const std::vector<double> keys = report["key_frames"];
    ASSERT_EQ(keys.size(), 40u);
    for (size_t k = 1; k < keys.size(); ++k) EXPECT_NEAR(keys[k] - keys[k - 1], fps / 30.0, 1e-3) << "key " << k;
    for (const auto& range : report["slider_ranges"]) {  // Blender clamps values to these
        EXPECT_LE(double(range[0]), 0.0);
        EXPECT_GE(double(range[1]), 1.0);
    }

    // Positions: ours (the PC2, in metres) against Blender's at the same samples.
    auto cache = readPointCache(dir + "/face.pc2");
    auto mesh = loadMesh(dir + "/face.obj");
    ASSERT_TRUE(cache.ok() && mesh.ok());
    ASSERT_EQ(report["vertex_count"], mesh->vertexCount());
    const double metres = 0.01;  // the demo's rig is in centimetres
    double error = 0, motion = 0;
    for (size_t s = 0; s < samples.size(); ++s) {
        const std::vector<double> positions = report["positions"][s];
        ASSERT_EQ(positions.size(), 3u * mesh->vertexCount());
        const std::vector<float>& ours = cache->samples[samples[s]];
        for (int v = 0; v < mesh->vertexCount(); ++v)
            for (int c = 0; c < 3; ++c) {
                const double truth = metres * ours[3 * v + c], rest = metres * mesh->vertices(v, c);
                error += std::pow(positions[3 * v + c] - truth, 2);
                motion += std::pow(truth - rest, 2);
            }
    }
    ASSERT_GT(motion, 0.0);
    const double unexplained = std::sqrt(error / motion);
    ::testing::Test::RecordProperty("blender_unexplained", std::to_string(unexplained));
    EXPECT_LE(unexplained, reported + 1e-4) << "Blender's frames leave " << unexplained << " of the motion unexplained, the export reported " << reported;
}

TEST(CliBlender, ImportsTheGlbAndPlaysOurFramesAtTheirTimes) {
    if (runCommand("command -v blender").exitCode != 0) GTEST_SKIP() << "Blender is not installed (scripts/install_deps.sh tests installs it)";
    const std::string dir = makeTempDir("blender");
    ASSERT_EQ(runFacedrive("demo --quiet --frames 40 --out " + dir).exitCode, 0);
    nlohmann::json report;
    ASSERT_NO_FATAL_FAILURE(expectBlenderPlaysOurFrames(dir, "rig.json", report));
    fs::remove_all(dir);
}

// A rig with blendshapes: the .glb's first shape keys are the face's own, by name.
TEST(CliBlender, ImportsTheFacesOwnShapesAsShapeKeys) {
    if (runCommand("command -v blender").exitCode != 0) GTEST_SKIP() << "Blender is not installed (scripts/install_deps.sh tests installs it)";
    const std::string dir = makeTempDir("blender_shapes");
    ASSERT_EQ(runFacedrive("demo --quiet --frames 40 --out " + dir).exitCode, 0);
    ASSERT_EQ(makePoseBasis(dir), "");
    nlohmann::json rig = nlohmann::json::parse(readText(dir + "/rig.json"));
    rig["blendshapes"] = "shapes";
    writeText(dir + "/rig_shapes.json", rig.dump());
    nlohmann::json report;
    ASSERT_NO_FATAL_FAILURE(expectBlenderPlaysOurFrames(dir, "rig_shapes.json", report));
    const std::vector<std::string> names = report["shape_key_names"];
    ASSERT_GE(names.size(), 4u);
    for (int s = 0; s < 4; ++s) EXPECT_EQ(names[s], kPoseShapes[s]);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fd::test
