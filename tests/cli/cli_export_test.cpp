// glTF export from the command line (`animate --out .glb`, `export`), checked by the
// Khronos glTF Validator (tests/gltf: npm ci there, as scripts/install_deps.sh tests does).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <facedrive/io/point_cache.h>
#include "cli/cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliExport : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("export_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        const auto run = runFacedrive("demo --quiet --frames 40 --out " + dir);
        ASSERT_EQ(run.exitCode, 0) << run.output;
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string dir;
};

TEST_F(CliExport, AnimateWritesAGlbTheValidatorAccepts) {
    const auto run = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --out " + dir + "/face.glb");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("morph targets"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("of the motion unexplained; normal targets: normals within"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("; 30 Hz)"), std::string::npos) << run.output;
    expectValidGltf(dir + "/face.glb");
}

TEST_F(CliExport, ExportOfAPointCacheTheValidatorAccepts) {
    const auto run = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/demo.pc2 --rate 30 --targets 4 --out " + dir + "/face.glb");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("4 components"), std::string::npos) << run.output;
    expectValidGltf(dir + "/face.glb");
    // One component cannot hold the demo's performance: the cap is said.
    const auto capped = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/demo.pc2 --rate 30 --max-targets 1 --out " + dir + "/one.glb");
    ASSERT_EQ(capped.exitCode, 0) << capped.output;
    EXPECT_NE(capped.output.find("the cap of --max-targets 1, short of 0.5%"), std::string::npos) << capped.output;
}

TEST_F(CliExport, MddHoldsThePointCacheAndItsTimes) {
    const auto run = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/demo.pc2 --rate 30 --out " + dir + "/face.mdd");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    auto cache = readPointCache(dir + "/demo.pc2");
    ASSERT_TRUE(cache.ok());
    const std::string mdd = readText(dir + "/face.mdd");
    const size_t frames = cache->samples.size(), points = cache->pointCount;
    ASSERT_EQ(mdd.size(), 8 + 4 * frames + 12 * frames * points);
    const auto bigEndianFloat = [&](size_t offset) {
        uint32_t bits = 0;
        for (int b = 0; b < 4; ++b) bits = (bits << 8) | static_cast<unsigned char>(mdd[offset + b]);
        float value;
        std::memcpy(&value, &bits, 4);
        return value;
    };
    EXPECT_FLOAT_EQ(bigEndianFloat(8 + 4 * 30), 1.0f);  // frame 30 at 30 Hz
    const size_t last = frames - 1;
    for (size_t i = 0; i < 3 * points; i += 97) EXPECT_EQ(bigEndianFloat(8 + 4 * frames + 4 * (3 * points * last + i)), cache->samples[last][i]);
}

TEST_F(CliExport, BadInputWritesNothing) {
    const std::string out = dir + "/face.glb";
    // A cache of another mesh: too few points.
    auto writer = PointCacheWriter::open(dir + "/other.pc2", 3, 2);
    ASSERT_TRUE(writer.ok());
    const float points[9] = {};
    writer->write(points);
    writer->write(points);
    ASSERT_TRUE(writer->finish().ok());
    auto run = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/other.pc2 --rate 30 --out " + out);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("other.pc2: 3 points per frame, the rig's mesh"), std::string::npos) << run.output;
    run = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/demo.pc2 --rate 30 --targets 41 --out " + out);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("41 targets asked for 40 frames"), std::string::npos) << run.output;
    for (const char* bad : {"--rate 0", "--rate 30 --targets 0"}) {
        run = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/demo.pc2 " + bad + " --out " + out);
        EXPECT_NE(run.exitCode, 0) << bad << ": " << run.output;
    }
    run = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/demo.pc2 --rate 30 --out " + dir + "/no/such/folder/face.glb");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    run = runFacedrive("export --rig " + dir + "/rig.json --anim " + dir + "/demo.pc2 --rate 30 --out " + dir + "/face.obj");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("export writes glTF binary (.glb) or MDD (.mdd) files"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace fd::test
