// `facedrive bake` and baked rigs in every command that takes --rig: the same output as
// the rig file, byte for byte, and clear refusals of what a baked rig cannot do.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <facedrive/runtime/baked_rig.h>
#include "cli/cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliBake : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("bake_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        const auto demo = runFacedrive("demo --quiet --frames 40 --out " + dir);
        ASSERT_EQ(demo.exitCode, 0) << demo.output;
        const auto bake = runFacedrive("bake --rig " + dir + "/rig.json --out " + dir + "/face.fdrig");
        ASSERT_EQ(bake.exitCode, 0) << bake.output;
        EXPECT_NE(bake.output.find("methods hybrid pbw rbf grbf biharmonic"), std::string::npos) << bake.output;
    }
    void TearDown() override { fs::remove_all(dir); }

    /// The demo's capture with marker column group `marker` empty over frames 10..25.
    std::string captureWithAGap(int marker) {
        std::istringstream in(readText(dir + "/capture.csv"));
        std::string out, line;
        for (int row = 0; std::getline(in, line); ++row) {
            if (row >= 11 && row <= 26) {
                std::vector<std::string> fields;
                std::stringstream cells(line);
                for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
                for (int c = 0; c < 3; ++c) fields[2 + 3 * marker + c].clear();
                line.clear();
                for (size_t f = 0; f < fields.size(); ++f) line += (f ? "," : "") + fields[f];
            }
            out += line + "\n";
        }
        const std::string path = dir + "/gap.csv";
        writeText(path, out);
        return path;
    }
    std::string dir;
};

TEST_F(CliBake, AnimateFromTheBakedRigEqualsTheRigFileByteForByte) {
    const std::string capture = captureWithAGap(12);
    for (const char* method : {"biharmonic", "hybrid", "grbf"}) {
        SCOPED_TRACE(method);
        const std::string common = std::string(" --quiet --max-gap 2 --method ") + method + " --mocap " + capture;
        const auto json = runFacedrive("animate --rig " + dir + "/rig.json --out " + dir + "/json.pc2" + common);
        const auto baked = runFacedrive("animate --rig " + dir + "/face.fdrig --out " + dir + "/baked.pc2" + common);
        ASSERT_EQ(json.exitCode, 0) << json.output;
        ASSERT_EQ(baked.exitCode, 0) << baked.output;
        const std::string a = readText(dir + "/json.pc2"), b = readText(dir + "/baked.pc2");
        ASSERT_GT(a.size(), 1000u);
        EXPECT_TRUE(a == b) << "the PC2 files differ";
    }
    // The report says where the rig came from.
    const auto report = runFacedrive("animate --rig " + dir + "/face.fdrig --mocap " + dir + "/capture.csv --out " + dir + "/r.pc2");
    EXPECT_NE(report.output.find("baked rig:  loaded in"), std::string::npos) << report.output;
}

TEST_F(CliBake, EveryCommandThatTakesARigTakesTheBakedOne) {
    for (const char* rig : {"rig.json", "face.fdrig"}) {
        SCOPED_TRACE(rig);
        const std::string r = dir + "/" + rig;
        const auto eval = runFacedrive("eval --json --method all --rig " + r + " --mocap " + dir + "/capture.csv --truth " + dir + "/demo.pc2");
        ASSERT_EQ(eval.exitCode, 0) << eval.output;
        writeText(dir + "/" + rig + ".eval", eval.output);
        const auto exported = runFacedrive("export --quiet --rig " + r + " --anim " + dir + "/demo.pc2 --rate 30 --out " + dir + "/" + rig + ".mdd");
        ASSERT_EQ(exported.exitCode, 0) << exported.output;
        const auto bench = runFacedrive("bench --json --backend cpu --frames 2 --method hybrid --rig " + r);
        ASSERT_EQ(bench.exitCode, 0) << bench.output;
        EXPECT_NE(bench.output.find("\"rig_load_s\":"), std::string::npos) << bench.output;
        const auto render =
            runFacedrive("render --rig " + r + " --anim " + dir + "/demo.pc2 --frames 5 --size 64x64 --color cells --out " + dir + "/" + rig + "_pictures");
        ASSERT_EQ(render.exitCode, 0) << render.output;
    }
    EXPECT_EQ(readText(dir + "/rig.json.eval"), readText(dir + "/face.fdrig.eval"));
    EXPECT_EQ(readText(dir + "/rig.json.mdd"), readText(dir + "/face.fdrig.mdd"));
    EXPECT_EQ(readText(dir + "/rig.json_pictures/frame_0005.png"), readText(dir + "/face.fdrig_pictures/frame_0005.png"));
}

TEST_F(CliBake, ABakedRigRefusesWhatItCannotDoAndWritesNothing) {
    const std::string animate = "animate --mocap " + dir + "/capture.csv --out " + dir + "/out.pc2 --rig ";
    auto expectRefused = [&](const std::string& args, const std::string& message) {
        const auto run = runFacedrive(args);
        EXPECT_EQ(run.exitCode, 1) << run.output;
        EXPECT_NE(run.output.find(message), std::string::npos) << run.output;
        EXPECT_FALSE(fs::exists(dir + "/out.pc2"));
    };
    expectRefused(animate + dir + "/face.fdrig --geodesics heat", "face.fdrig is a baked rig: --geodesics is an option of the precompute");
    ASSERT_EQ(runFacedrive("bake --quiet --method hybrid --rig " + dir + "/rig.json --out " + dir + "/hybrid.fdrig").exitCode, 0);
    expectRefused(animate + dir + "/hybrid.fdrig --method biharmonic", "hybrid.fdrig was baked without the tables of method biharmonic");
    // Another mesh: its first vertex moved to the origin.
    std::string obj = readText(dir + "/face.obj");
    const size_t first = obj.find("\nv ") + 1;
    obj.replace(first, obj.find('\n', first) - first, "v 0 0 0");
    writeText(dir + "/other.obj", obj);
    expectRefused(animate + dir + "/face.fdrig --mesh " + dir + "/other.obj", "was baked for another mesh than");
    const auto same = runFacedrive(animate + dir + "/face.fdrig --quiet --mesh " + dir + "/face.obj");
    EXPECT_EQ(same.exitCode, 0) << same.output;
    fs::remove(dir + "/out.pc2");
    // Damaged files.
    const std::string baked = readText(dir + "/face.fdrig");
    writeText(dir + "/cut.fdrig", baked.substr(0, baked.size() / 2));
    expectRefused(animate + dir + "/cut.fdrig", "cut.fdrig: ");
    std::string flipped = baked;
    flipped[baked.size() / 2] ^= 1;
    writeText(dir + "/flipped.fdrig", flipped);
    expectRefused(animate + dir + "/flipped.fdrig", "flipped.fdrig: checksum mismatch");
    // bake's own refusals.
    expectRefused("bake --rig " + dir + "/face.fdrig --out " + dir + "/out.pc2", "is baked already");
    expectRefused("bake --rig " + dir + "/rig.json --method hybrid,nope --out " + dir + "/out.pc2", "--method: 'nope' is not a method");
    expectRefused("bake --rig " + dir + "/rig.json --out " + dir + "/no/such/folder/face.fdrig", "no/such/folder");
}

// The texts a baked rig carries reach the terminal escaped, like any input.
TEST_F(CliBake, ItsTextsAreEscapedOnTheTerminal) {
    auto baked = readBakedRig(dir + "/face.fdrig");
    ASSERT_TRUE(baked.ok()) << baked.error().message;
    writeText(dir + "/loud.fdrig", formatBakedRig(baked->file, baked->runtime, "geodesics \x1b[31mred\x1b[0m"));
    const auto run = runFacedrive("animate --rig " + dir + "/loud.fdrig --mocap " + dir + "/capture.csv --out " + dir + "/loud.pc2");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output.find('\x1b'), std::string::npos);
    EXPECT_NE(run.output.find("geodesics \\x1B[31mred"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace fd::test
