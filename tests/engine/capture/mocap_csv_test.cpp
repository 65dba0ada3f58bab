// Marker CSV parsing: layout, missing samples, errors.
#include <facedrive/capture/mocap_csv.h>

#include <gtest/gtest.h>

#include <cmath>

namespace fd {
namespace {

TEST(MocapCsv, ReadsLabelsFramesRateAndGaps) {
    const std::string text =
        "# a capture\n"
        "frame,time_s,A_X,A_Y,A_Z,B_X,B_Y,B_Z\n"
        "10,0.0,1,2,3,4,5,6\n"
        "11,0.5,1.5,2,3,,5,6\n"
        "12,1.0,1,2,3,NaN,NaN,NaN\n";
    auto m = parseMocapCsv(text, "c.csv");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->labels, (std::vector<std::string>{"A", "B"}));
    EXPECT_EQ(m->frameCount(), 3);
    EXPECT_EQ(m->firstFrame, 10);
    EXPECT_DOUBLE_EQ(m->rateHz, 2.0);
    EXPECT_DOUBLE_EQ(m->positions(1, 0), 1.5);
    EXPECT_FALSE(m->missing(0, 1));
    EXPECT_TRUE(m->missing(1, 1));  // one empty component makes the sample missing
    EXPECT_TRUE(std::isnan(m->positions(1, 4)));
    EXPECT_TRUE(m->missing(2, 1));
    EXPECT_EQ(m->missingCount(), 2);
}

TEST(MocapCsv, RoundTripsThroughFormat) {
    auto m = parseMocapCsv("frame,A_X,A_Y,A_Z\n0,1,2,3\n1,,,\n", "c.csv");
    ASSERT_TRUE(m.ok());
    auto back = parseMocapCsv(formatMocapCsv(*m), "again.csv");
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->positions(0, 2), 3.0);
    EXPECT_TRUE(back->missing(1, 0));
}

TEST(MocapCsv, ErrorsNameLineColumnAndProblem) {
    const std::pair<const char*, const char*> cases[] = {
        {"A_X,A_Y,A_Z\n1,2,abc\n", "c.csv:2: column 'A_Z': 'abc' is not a number"},
        {"A_X,A_Y,A_Z\n1,2,inf\n", "c.csv:2: column 'A_Z': infinite value"},
        {"A_X,A_Y,A_Z\n1,2,1e999\n", "c.csv:2: column 'A_Z': infinite value"},
        {"A_X,A_Y,A_Z\n1,2\n", "c.csv:2: expected 3 fields (as in the header), found 2"},
        {"A_X,A_Y\n1,2\n", "c.csv:1: marker 'A' lacks one of its _X, _Y, _Z columns"},
        {"A_X,A_Y,A_Z,A_X\n1,2,3,4\n", "c.csv:1: duplicate column 'A_X'"},
        {"A_X,A_Y,A_Z,weird\n1,2,3,4\n", "c.csv:1: column 'weird' is not"},
        {"# only\nA_X,A_Y,A_Z\n", "c.csv:2: header but no frames"},
        {"", "c.csv: empty file"},
    };
    for (const auto& [text, message] : cases) {
        auto m = parseMocapCsv(text, "c.csv");
        ASSERT_FALSE(m.ok()) << text;
        EXPECT_NE(m.error().message.find(message), std::string::npos) << m.error().message;
    }
}

}  // namespace
}  // namespace fd
