// Landmark files: layout, missing samples, round trip, errors that name the place.
#include <facedrive/capture/landmark_track.h>

#include <gtest/gtest.h>

#include <cmath>

namespace fd {
namespace {

const char* kFile =
    "# facedrive landmarks v1 image=640x480 fov=30\n"
    "frame,time_s,a_x,a_y,b_x,b_y\n"
    "0,0.0,10.5,20.25,30,40\n"
    "1,0.04,,,31,41\n"
    "2,0.08,nan,nan,NaN,\n";

TEST(LandmarkTrack, ReadsPointsTimesSizeAndMissingSamples) {
    auto t = parseLandmarkCsv(kFile, "l.csv");
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->labels, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(t->width, 640);
    EXPECT_EQ(t->height, 480);
    EXPECT_DOUBLE_EQ(t->fovDegrees, 30.0);
    EXPECT_EQ(t->frameCount(), 3);
    EXPECT_DOUBLE_EQ(t->points(0, 1), 20.25);
    EXPECT_TRUE(t->missing(1, 0));
    EXPECT_FALSE(t->missing(1, 1));
    EXPECT_TRUE(t->missing(2, 1));  // one coordinate missing: the point is
    EXPECT_EQ(t->framesWithoutFace(), 1);
    EXPECT_NEAR(t->rateHz, 25.0, 1e-9);
}

TEST(LandmarkTrack, RoundTripsThroughFormat) {
    auto t = parseLandmarkCsv(kFile, "l.csv");
    ASSERT_TRUE(t.ok());
    const std::string text = formatLandmarkCsv(*t);
    EXPECT_TRUE(looksLikeLandmarkCsv(text));
    auto back = parseLandmarkCsv(text, "again.csv");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->labels, t->labels);
    EXPECT_EQ(back->width, 640);
    EXPECT_DOUBLE_EQ(back->points(0, 0), 10.5);
    EXPECT_DOUBLE_EQ(back->points(1, 3), 41.0);
    EXPECT_TRUE(back->missing(1, 0));
    EXPECT_EQ(back->times, t->times);
}

TEST(LandmarkTrack, NamesTheIbugLayout) {
    const auto& names = faceLandmarkNames();
    ASSERT_EQ(static_cast<int>(names.size()), kFaceLandmarkCount);
    EXPECT_EQ(names[0], "jaw_0");
    EXPECT_EQ(names[16], "jaw_16");
    EXPECT_EQ(names[30], "nose_bridge_3");
    EXPECT_EQ(names[36], "right_eye_0");
    EXPECT_EQ(names[48], "outer_lip_0");
    EXPECT_EQ(names[67], "inner_lip_7");
    EXPECT_TRUE(isContourLandmark(16));
    EXPECT_FALSE(isContourLandmark(17));
}

TEST(LandmarkTrack, BadFilesFailNamingThePlaceAndProblem) {
    const std::string head = "# facedrive landmarks v1 image=64x48\n";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"frame,A_X,A_Y,A_Z\n0,1,2,3\n", "l.csv:1: not a landmark file"},
        {"# facedrive landmarks v1\nframe,time_s,a_x,a_y\n", "l.csv:1: the first line gives no image"},
        {"# facedrive landmarks v1 image=0x48\n", "out of range"},
        {"# facedrive landmarks v1 image=99999x48\n", "out of range"},
        {"# facedrive landmarks v1 image=64xq\n", "is not WIDTHxHEIGHT"},
        {"# facedrive landmarks v1 image=64x48 fov=400\n", "field of view"},
        {head + "frame,time_s,a_x\n", "l.csv:2: point 'a' lacks"},
        {head + "frame,time_s,a_x,a_y,a_x\n", "duplicate column 'a_x'"},
        {head + "frame,time_s,a_q\n", "column 'a_q' is not"},
        {head + "frame,a_x,a_y\n0,1,2\n", "no time_s column"},
        {head + "frame,time_s,a_x,a_y\n0,0,1\n", "l.csv:3: expected 4 fields"},
        {head + "frame,time_s,a_x,a_y\n0,0,one,2\n", "l.csv:3: column 'a_x': 'one' is not a number"},
        {head + "frame,time_s,a_x,a_y\n0,0,inf,2\n", "infinite value"},
        {head + "frame,time_s,a_x,a_y\n0,1,1,2\n1,1,1,2\n", "l.csv:4: time"},
        {head + "frame,time_s,a_x,a_y\n0,,1,2\n", "'time_s' is empty"},
        {head + "frame,time_s,a_x,a_y\n", "header but no frames"},
        {head, "no header row"},
    };
    for (const auto& [text, expected] : cases) {
        auto t = parseLandmarkCsv(text, "l.csv");
        ASSERT_FALSE(t.ok()) << text;
        EXPECT_NE(t.error().message.find(expected), std::string::npos) << t.error().message << "\nfor:\n" << text;
    }
}

TEST(LandmarkTrack, UntrustedTextIsQuotedPrintably) {
    auto t = parseLandmarkCsv("# facedrive landmarks v1 image=64x48\nframe,time_s,\x1b[31m_x\n", "l.csv");
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.error().message.find('\x1b'), std::string::npos) << t.error().message;
}

}  // namespace
}  // namespace fd
