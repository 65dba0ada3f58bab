// TRC parsing and writing.
#include <facedrive/capture/mocap_trc.h>

#include <gtest/gtest.h>

namespace fd {
namespace {

const char* kTrc =
    "PathFileType\t4\t(X/Y/Z)\tsmall.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "60.00\t60.00\t3\t2\tmm\t60.00\t1\t3\n"
    "Frame#\tTime\tNose\t\t\tChin\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "7\t0.000\t1.5\t2\t3\t4\t5\t6\n"
    "8\t0.017\t1.6\t2\t3\t\t\t\n"
    "9\t0.033\t1.7\t2\t3\t4.2\t5\t6\n";

TEST(MocapTrc, ReadsHeaderMarkersAndGaps) {
    auto m = parseTrc(kTrc, "small.trc");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->labels, (std::vector<std::string>{"Nose", "Chin"}));
    EXPECT_EQ(m->frameCount(), 3);
    EXPECT_EQ(m->firstFrame, 7);
    EXPECT_DOUBLE_EQ(m->rateHz, 60.0);
    EXPECT_EQ(m->units, "mm");
    EXPECT_DOUBLE_EQ(m->positions(2, 0), 1.7);
    EXPECT_TRUE(m->missing(1, 1));
    EXPECT_DOUBLE_EQ(m->positions(2, 3), 4.2);
}

TEST(MocapTrc, RoundTripsThroughFormat) {
    auto m = parseTrc(kTrc, "small.trc");
    ASSERT_TRUE(m.ok());
    auto back = parseTrc(formatTrc(*m, "again.trc"), "again.trc");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->labels, m->labels);
    EXPECT_EQ(back->firstFrame, 7);
    EXPECT_DOUBLE_EQ(back->positions(2, 3), 4.2);
    EXPECT_TRUE(back->missing(1, 1));
}

TEST(MocapTrc, ErrorsNameLineAndProblem) {
    std::string text = kTrc;
    const std::pair<std::string, const char*> cases[] = {
        {"hello\n", "t.trc:1: not a TRC file"},
        {text.substr(0, text.find("Frame#")), "t.trc:3: truncated TRC header"},
        {std::string(kTrc).replace(std::string(kTrc).find("60.00\t60.00"), 5, "0"), "t.trc:3: DataRate '0' is not a positive number"},
        {std::string(kTrc).replace(std::string(kTrc).find("\tmm\t"), 4, "\tin\t"), "t.trc:3: unknown Units 'in'"},
        {std::string(kTrc).replace(std::string(kTrc).find("1.6"), 3, "x.y"), "t.trc:8: column 3: 'x.y' is not a number"},
        {std::string(kTrc).replace(std::string(kTrc).find("\tChin"), 5, "\tNose"), "t.trc:4: duplicate marker 'Nose'"},
        {text.substr(0, text.find("7\t0.000")), "t.trc:6: header but no frames"},
    };
    for (const auto& [content, message] : cases) {
        auto m = parseTrc(content, "t.trc");
        ASSERT_FALSE(m.ok()) << message;
        EXPECT_NE(m.error().message.find(message), std::string::npos) << m.error().message;
    }
}

}  // namespace
}  // namespace fd
