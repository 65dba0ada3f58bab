// Videos as captures, end to end on the built-in face: its performance rendered to a video
// (facedrive render), tracked (facedrive track, dlib), a rig made from the head's renders
// (rig --video), animated and compared with the performance that made the video; and bad
// videos refused naming the file.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include <facedrive/capture/landmark_track.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include "cli/cli_runner.h"
#include "cli/png_file.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRenderFov = "28.6479";  // facedrive render's camera: 0.5 rad vertically

class CliVideo : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new std::string(makeTempDir("video"));
        if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) return;  // each test skips
        const auto demo = runFacedrive("demo --quiet --frames 40 --out " + *dir);
        ASSERT_EQ(demo.exitCode, 0) << demo.output;
        const auto render = runFacedrive("render --rig " + *dir + "/rig.json --anim " + *dir + "/demo.pc2 --frames all --size 320x320 --no-labels --out " +
                                         *dir + "/frames --video " + *dir + "/take.mp4");
        ASSERT_EQ(render.exitCode, 0) << render.output;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir);
        delete dir;
    }
    void SetUp() override {
        if (!fs::exists(*dir + "/take.mp4")) GTEST_SKIP() << "ffmpeg not installed: no video to track";
    }
    static std::string* dir;
};
std::string* CliVideo::dir = nullptr;

TEST_F(CliVideo, TrackWritesSixtyEightPointsEveryFrameAndAPreview) {
    const auto run =
        runFacedrive("track " + *dir + "/take.mp4 --out " + *dir + "/landmarks.csv --fov " + kRenderFov + " --preview " + *dir + "/sheet.png --json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto summary = nlohmann::json::parse(run.output);
    EXPECT_EQ(summary["frames"], 40);
    EXPECT_EQ(summary["without_face"], 0);
    auto track = readLandmarkCsv(*dir + "/landmarks.csv");
    ASSERT_TRUE(track.ok()) << track.error().message;
    EXPECT_EQ(track->labels, faceLandmarkNames());
    EXPECT_EQ(track->width, 320);
    EXPECT_EQ(track->height, 320);
    EXPECT_NEAR(track->fovDegrees, 28.6479, 1e-9);
    EXPECT_EQ(track->frameCount(), 40);
    EXPECT_NEAR(track->rateHz, 30.0, 1e-6);
    EXPECT_EQ(track->framesWithoutFace(), 0);
    // The face fills the middle of the frame: the nose tip near the centre, the chin below it.
    const int nose = 30, chin = 8;
    EXPECT_NEAR(track->points(0, 2 * nose), 160.0, 20.0);
    EXPECT_GT(track->points(0, 2 * chin + 1), track->points(0, 2 * nose + 1) + 40.0);
    const Png sheet = readPng(*dir + "/sheet.png");
    EXPECT_GT(sheet.width, 320);
    // The preview as a video: every frame, at the take's rate.
    const auto mp4 = runFacedrive("track " + *dir + "/take.mp4 --quiet --out " + *dir + "/again.csv --preview " + *dir + "/preview.mp4");
    ASSERT_EQ(mp4.exitCode, 0) << mp4.output;
    const auto info = runFacedrive("info --json " + *dir + "/preview.mp4");
    ASSERT_EQ(info.exitCode, 0) << info.output;
    const auto video = nlohmann::json::parse(info.output);
    EXPECT_EQ(video["width"], 320);
    EXPECT_NEAR(video["rate_hz"].get<double>(), 30.0, 1e-6);
    EXPECT_EQ(video["frames_said"], 40);
    EXPECT_EQ(video["faces_in_first_frame"], 1);
}

TEST_F(CliVideo, ARigFromTheHeadsRendersAnimatesFromTheVideoAsFromItsLandmarks) {
    const auto rig = runFacedrive("rig --mesh " + *dir + "/face.obj --video " + *dir + "/take.mp4 --out " + *dir + "/video_rig.json");
    ASSERT_EQ(rig.exitCode, 0) << rig.output;
    EXPECT_NE(rig.output.find("the 68 facial landmarks"), std::string::npos) << rig.output;
    const auto rigJson = nlohmann::json::parse(readText(*dir + "/video_rig.json"));
    EXPECT_EQ(rigJson["features"].size(), 68u);
    EXPECT_TRUE(rigJson["features"].contains("outer_lip_3"));
    // Where they landed on the built-in face (+Y up, +Z out of the face): the nose's tip on its
    // most forward part, the mouth's corners either side of the middle below it, the eyes'
    // outer corners wider apart than their inner ones, the chin lowest.
    auto mesh = loadMesh(*dir + "/face.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const auto at = [&](const char* name) { return Eigen::Vector3d(mesh->vertices.row(rigJson["features"][name].get<int>())); };
    const double zMin = mesh->vertices.col(2).minCoeff(), zMax = mesh->vertices.col(2).maxCoeff();
    EXPECT_GT(at("nose_bridge_3").z(), zMax - 0.1 * (zMax - zMin));
    EXPECT_LT(at("outer_lip_0").x(), 0.0);  // the subject's right mouth corner: -X
    EXPECT_GT(at("outer_lip_6").x(), 0.0);
    EXPECT_LT(at("outer_lip_3").y(), at("nose_base_2").y());
    EXPECT_LT(at("jaw_8").y(), at("outer_lip_9").y());
    EXPECT_GT(std::abs(at("right_eye_0").x() - at("left_eye_3").x()), std::abs(at("right_eye_3").x() - at("left_eye_0").x()));

    const auto fromVideo =
        runFacedrive("animate --rig " + *dir + "/video_rig.json --mocap " + *dir + "/take.mp4 --fov " + kRenderFov + " --out " + *dir + "/from_video.pc2");
    ASSERT_EQ(fromVideo.exitCode, 0) << fromVideo.output;
    const auto track = runFacedrive("track " + *dir + "/take.mp4 --quiet --out " + *dir + "/tracked.csv --fov " + kRenderFov);
    ASSERT_EQ(track.exitCode, 0) << track.output;
    const auto fromLandmarks = runFacedrive("animate --rig " + *dir + "/video_rig.json --mocap " + *dir + "/tracked.csv --out " + *dir + "/from_landmarks.pc2");
    ASSERT_EQ(fromLandmarks.exitCode, 0) << fromLandmarks.output;
    const std::string a = readText(*dir + "/from_video.pc2"), b = readText(*dir + "/from_landmarks.pc2");
    EXPECT_GT(a.size(), 40u * 5000 * 12);
    EXPECT_TRUE(a == b) << "the landmark file is the video's tracking, nothing less";

    // Against the performance that made the video: closer than the face left at rest (measured
    // 0.91 unexplained: dlib's landmarks on this untextured face err by about as much as it moves).
    const auto eval = runFacedrive("eval --json --rig " + *dir + "/video_rig.json --mocap " + *dir + "/take.mp4 --fov " + kRenderFov + " --truth " + *dir +
                                   "/demo.pc2 --method biharmonic");
    ASSERT_EQ(eval.exitCode, 0) << eval.output;
    const std::string line = eval.output.substr(eval.output.find('{'));
    const auto result = nlohmann::json::parse(line.substr(0, line.find('\n')));
    EXPECT_LT(result["unexplained_motion"].get<double>(), 1.0);
}

// `live --video` on a file: played at its frame rate (as a camera gives frames), each frame
// tracked and lifted as it comes, and the recording is what animate writes from the video.
// (Both uncleaned: the whole-take cleaner smooths jittering landmarks, live leaves that to
// --one-euro; docs/CLEANING.md.)
TEST_F(CliVideo, LiveFromTheVideoAtItsRateRecordsWhatAnimateWrites) {
    const auto rig = runFacedrive("rig --quiet --mesh " + *dir + "/face.obj --video " + *dir + "/take.mp4 --out " + *dir + "/live_rig.json");
    ASSERT_EQ(rig.exitCode, 0) << rig.output;
    const std::string common = " --rig " + *dir + "/live_rig.json --fov " + kRenderFov + " --clean none --out " + *dir;
    const auto animate = runFacedrive("animate --quiet --mocap " + *dir + "/take.mp4" + common + "/animate_video.pc2");
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    const auto started = std::chrono::steady_clock::now();
    const auto live = runFacedrive("live --json --video " + *dir + "/take.mp4" + common + "/live_video.pc2");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    ASSERT_EQ(live.exitCode, 0) << live.output;
    const auto summary = nlohmann::json::parse(live.output.substr(live.output.rfind("{\"received\"")));
    EXPECT_EQ(summary["applied"], 40);
    EXPECT_EQ(summary["stopped"], "end of video");
    EXPECT_GT(summary["latency_ms_p50"].get<double>(), 0.0);  // from each frame's arrival: tracking, lifting, solving, deforming
    EXPECT_GE(seconds, 39 / 30.0) << "40 frames at 30 fps are played in no less than 1.3 s";
    auto offline = readPointCache(*dir + "/animate_video.pc2"), recorded = readPointCache(*dir + "/live_video.pc2");
    auto mesh = loadMesh(*dir + "/face.obj");
    ASSERT_TRUE(offline.ok() && recorded.ok() && mesh.ok());
    ASSERT_EQ(recorded->samples.size(), offline->samples.size());
    const double tolerance = 1e-5 * boundingBoxDiagonal(mesh->vertices);
    for (size_t k = 0; k < offline->samples.size(); ++k)
        for (size_t i = 0; i < offline->samples[k].size(); ++i)
            ASSERT_LE(std::abs(recorded->samples[k][i] - offline->samples[k][i]), tolerance) << "frame " << k;
    // A camera that is not there, and a rig without landmarks: errors naming them.
    const auto noCamera = runFacedrive("live --rig " + *dir + "/live_rig.json --video /dev/video_none --quiet");
    EXPECT_NE(noCamera.exitCode, 0);
    EXPECT_NE(noCamera.output.find("/dev/video_none"), std::string::npos) << noCamera.output;
    const auto markerRig = runFacedrive("live --rig " + *dir + "/rig.json --video " + *dir + "/take.mp4 --quiet");
    EXPECT_NE(markerRig.exitCode, 0);
    EXPECT_NE(markerRig.output.find("facedrive rig --video"), std::string::npos) << markerRig.output;
}

TEST_F(CliVideo, TheHeadsTurnComesOutAsItsMotion) {
    // The performance rendered with the head turning 15 degrees each way (yaw = 15 sin(2 pi k / 40)).
    const auto turn = runFacedrive("render --rig " + *dir + "/rig.json --anim " + *dir + "/demo.pc2 --frames all --size 320x320 --no-labels --turn 15 --out " +
                                   *dir + "/turned --video " + *dir + "/turn.mp4");
    ASSERT_EQ(turn.exitCode, 0) << turn.output;
    const auto rig = runFacedrive("rig --quiet --mesh " + *dir + "/face.obj --video " + *dir + "/turn.mp4 --out " + *dir + "/turn_rig.json");
    ASSERT_EQ(rig.exitCode, 0) << rig.output;
    const auto run = runFacedrive("animate --quiet --rig " + *dir + "/turn_rig.json --mocap " + *dir + "/turn.mp4 --fov " + kRenderFov + " --out " + *dir +
                                  "/turn.pc2 --head-out " + *dir + "/head.csv");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const std::string text = readText(*dir + "/head.csv");
    ASSERT_EQ(text.substr(0, text.find('\n')), "frame,time_s,yaw_deg,pitch_deg,roll_deg,x,y,z");
    double squared = 0;
    int frames = 0;
    for (size_t at = text.find('\n') + 1; at < text.size(); at = text.find('\n', at) + 1, ++frames) {
        int k = 0;
        double time = 0, yaw = 0;
        ASSERT_EQ(std::sscanf(text.c_str() + at, "%d,%lf,%lf", &k, &time, &yaw), 3) << text.substr(at, 80);
        const double truth = 15.0 * std::sin(2.0 * std::numbers::pi * k / 40.0);
        squared += (yaw - truth) * (yaw - truth);
    }
    EXPECT_EQ(frames, 40);
    EXPECT_LT(std::sqrt(squared / frames), 3.0) << "measured 1.8 degrees RMS (dlib's landmarks on the untextured demo face)";
}

TEST_F(CliVideo, AFolderOfFramesWithATitleCardFirstIsMissingSamplesThenTheFace) {
    // Three frames of the head in profile (no frontal face: a title card), then the
    // performance's first 20 frames, as PNG files in name order.
    const auto back = runFacedrive("render --rig " + *dir + "/rig.json --anim " + *dir +
                                   "/demo.pc2 --frames 0,1,2 --size 320x320 --view profile --no-labels --out " + *dir + "/card");
    ASSERT_EQ(back.exitCode, 0) << back.output;
    const std::string folder = *dir + "/folder";
    fs::create_directories(folder);
    for (int k = 0; k < 3; ++k) fs::copy_file(*dir + "/card/frame_000" + std::to_string(k) + ".png", folder + "/a_" + std::to_string(k) + ".png");
    for (int k = 0; k < 20; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", k);
        fs::copy_file(*dir + "/frames/" + name, folder + "/b_" + name);
    }
    const auto track = runFacedrive("track " + folder + " --fps 25 --json --out " + *dir + "/folder.csv");
    ASSERT_EQ(track.exitCode, 0) << track.output;
    const auto summary = nlohmann::json::parse(track.output);
    EXPECT_EQ(summary["frames"], 23);
    EXPECT_EQ(summary["without_face"], 3);
    auto landmarks = readLandmarkCsv(*dir + "/folder.csv");
    ASSERT_TRUE(landmarks.ok()) << landmarks.error().message;
    EXPECT_NEAR(landmarks->rateHz, 25.0, 1e-6);
    EXPECT_TRUE(landmarks->missing(2, 30));
    EXPECT_FALSE(landmarks->missing(3, 30));
    // Animated: the neutral frame is the first with a face, the card's frames are said and kept.
    const auto rig = runFacedrive("rig --quiet --mesh " + *dir + "/face.obj --video " + folder + " --out " + *dir + "/folder_rig.json");
    ASSERT_EQ(rig.exitCode, 0) << rig.output;
    const auto animate =
        runFacedrive("animate --rig " + *dir + "/folder_rig.json --mocap " + folder + " --fov " + kRenderFov + " --out " + *dir + "/folder.pc2");
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    EXPECT_NE(animate.output.find("3 of 23 frames show no face"), std::string::npos) << animate.output;
    EXPECT_EQ(fs::file_size(*dir + "/folder.pc2"), 32u + 23u * 5379u * 12u);  // every frame, the card's at rest
}

TEST_F(CliVideo, BadVideosFailNamingTheFileWithoutOutput) {
    writeText(*dir + "/fake.mp4", "this is not a video\n");
    const std::string cut = *dir + "/cut.mp4";
    {
        const std::string whole = readText(*dir + "/take.mp4");
        writeText(cut, whole.substr(0, whole.size() / 3));
    }
    fs::create_directories(*dir + "/empty_folder");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {*dir + "/fake.mp4", "not a video FFmpeg can open"},
        {*dir + "/missing.mp4", "no such file"},
        {*dir + "/empty_folder", "holds no PNG or JPEG image"},
    };
    for (const auto& [video, expected] : cases) {
        const auto run = runFacedrive("track " + video + " --out " + *dir + "/bad.csv");
        EXPECT_EQ(run.exitCode, 1) << video << ": " << run.output;
        EXPECT_NE(run.output.find(expected), std::string::npos) << run.output;
        EXPECT_NE(run.output.find(fs::path(video).filename().string()), std::string::npos) << run.output;
        EXPECT_FALSE(fs::exists(*dir + "/bad.csv"));
    }
    // A truncated file: the frames before the cut are read or it is refused, never a crash.
    const auto truncated = runFacedrive("track " + cut + " --out " + *dir + "/cut.csv");
    EXPECT_TRUE(truncated.exitCode == 0 || truncated.exitCode == 1) << truncated.output;
    if (truncated.exitCode == 1) EXPECT_NE(truncated.output.find("cut.mp4"), std::string::npos) << truncated.output;
}

TEST_F(CliVideo, AVideoWithoutAFaceIsAnErrorAndARigWithoutLandmarksSaysHowToMakeOne) {
    // In profile the frontal detector sees no face (from the back it sees the inside of the mask).
    const auto back = runFacedrive("render --rig " + *dir + "/rig.json --anim " + *dir +
                                   "/demo.pc2 --frames 0,1,2 --size 320x320 --view profile --no-labels --out " + *dir + "/back --video " + *dir + "/back.mp4");
    ASSERT_EQ(back.exitCode, 0) << back.output;
    const auto noFace = runFacedrive("track " + *dir + "/back.mp4 --out " + *dir + "/none.csv");
    EXPECT_EQ(noFace.exitCode, 1);
    EXPECT_NE(noFace.output.find("no face found in any of its 3 frames"), std::string::npos) << noFace.output;
    EXPECT_FALSE(fs::exists(*dir + "/none.csv"));
    const auto markerRig = runFacedrive("animate --rig " + *dir + "/rig.json --mocap " + *dir + "/take.mp4 --out " + *dir + "/wrong.pc2");
    EXPECT_EQ(markerRig.exitCode, 1);
    EXPECT_NE(markerRig.output.find("facedrive rig --video"), std::string::npos) << markerRig.output;
    EXPECT_FALSE(fs::exists(*dir + "/wrong.pc2"));
}

}  // namespace
}  // namespace fd::test
