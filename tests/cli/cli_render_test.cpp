// `facedrive render` end to end on the demo's output: files, sizes, the error overlay
// of a cache against itself, and --video with and without ffmpeg.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "cli/cli_runner.h"
#include "cli/png_file.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliRender : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new std::string(makeTempDir("render"));
        const auto demo = runFacedrive("demo --quiet --frames 6 --out " + *dir);
        ASSERT_EQ(demo.exitCode, 0) << demo.output;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir);
        delete dir;
    }
    std::string render(const std::string& options, const std::string& out) {
        return "render --rig " + *dir + "/rig.json --anim " + *dir + "/demo.pc2 --out " + *dir + "/" + out + " " + options;
    }
    static std::string* dir;
};
std::string* CliRender::dir = nullptr;

TEST_F(CliRender, WritesEachFrameAndTheSheet) {
    const auto run = runFacedrive(render("--frames 0,5 --size 200x160 --view three-quarter --sheet", "skin"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Png frame = readPng(*dir + "/skin/frame_0005.png"), sheet = readPng(*dir + "/skin/sheet.png");
    EXPECT_EQ(frame.width, 200);
    EXPECT_EQ(frame.height, 160 + 24);  // the label row above the panel
    EXPECT_EQ(sheet.width, 400);        // two frames, two columns
    EXPECT_TRUE(fs::exists(*dir + "/skin/frame_0000.png"));
}

/// Pixels of the panel (below the label row, left of the legend) that are not background,
/// and of those, how many have the hue of `albedo` (a scalar multiple of it, as lit).
std::pair<int, int> hueCount(const Png& png, const float albedo[3]) {
    int face = 0, matching = 0;
    const uint8_t* background = png.at(png.width - 1, png.height - 1);
    for (int y = 30; y < png.height; ++y)
        for (int x = 0; x < png.width - 90; ++x) {  // the legend and its labels sit in the right 90 pixels
            const uint8_t* p = png.at(x, y);
            if (std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) < 6 || p[2] < 60) continue;
            ++face;
            const double scale = p[2] / (255.0 * albedo[2]);
            const bool same = std::abs(p[0] - 255.0 * albedo[0] * scale) <= 2.0 && std::abs(p[1] - 255.0 * albedo[1] * scale) <= 2.0;
            matching += same;
        }
    return {face, matching};
}

TEST_F(CliRender, ErrorOfACacheAgainstItselfIsUniformlyTheZeroColor) {
    const float zero[3] = {0.16f, 0.24f, 0.62f};  // heatColour(0), host/cli/preview_colors.cpp
    const auto same = runFacedrive(render("--frames 5 --size 240x240 --color error --truth " + *dir + "/demo.pc2", "error"));
    ASSERT_EQ(same.exitCode, 0) << same.output;
    const auto [face, matching] = hueCount(readPng(*dir + "/error/frame_0005.png"), zero);
    EXPECT_GT(face, 5000);
    EXPECT_EQ(matching, face);
    // The same check sees motion: the displacement map of the same frame is not all zero colour.
    const auto moved = runFacedrive(render("--frames 5 --size 240x240 --color displacement", "displacement"));
    ASSERT_EQ(moved.exitCode, 0) << moved.output;
    const auto [movedFace, movedMatching] = hueCount(readPng(*dir + "/displacement/frame_0005.png"), zero);
    EXPECT_GT(movedFace - movedMatching, movedFace / 100);
}

TEST_F(CliRender, CellsAndWeightsOverlaysRender) {
    for (const char* options : {"--color cells", "--color weights --feature Chin_M", "--color weights --feature Chin_M --method hybrid"}) {
        const auto run = runFacedrive(render(std::string("--frames 0 --size 120x120 ") + options, "overlay"));
        EXPECT_EQ(run.exitCode, 0) << options << "\n" << run.output;
    }
    const auto unknown = runFacedrive(render("--frames 0 --color weights --feature Nose_Tip_X", "overlay"));
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_NE(unknown.output.find("--feature: 'Nose_Tip_X' is not a feature of the rig"), std::string::npos) << unknown.output;
    const auto late = runFacedrive(render("--frames 99", "overlay"));
    EXPECT_EQ(late.exitCode, 1);
    EXPECT_NE(late.output.find("--frames: frame 99, the caches have 6"), std::string::npos) << late.output;
}

TEST_F(CliRender, VideoNeedsFfmpegAndSaysSo) {
    const std::string video = *dir + "/preview.mp4";
    const char* path = std::getenv("PATH");
    const std::string saved = path ? path : "";
    setenv("PATH", "/nonexistent", 1);  // the child finds no ffmpeg
    const auto without = runFacedrive(render("--frames all --size 64x64 --video " + video, "video"));
    setenv("PATH", saved.c_str(), 1);
    EXPECT_EQ(without.exitCode, 1);
    EXPECT_NE(without.output.find("apt-get install ffmpeg"), std::string::npos) << without.output;
    EXPECT_FALSE(fs::exists(video));
    if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg not installed: the encoding itself is not tested";
    const auto with = runFacedrive(render("--frames all --size 64x64 --video " + video, "video"));
    ASSERT_EQ(with.exitCode, 0) << with.output;
    EXPECT_GT(fs::file_size(video), 1000u);
}

}  // namespace
}  // namespace fd::test
