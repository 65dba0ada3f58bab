// The C3D reader on the real c3d.org samples (when ../shared/data is there) and on
// files the test writes itself, one per processor type and quirk.
#include <facedrive/capture/mocap_c3d.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "support/c3d_writer.h"

namespace fd {
namespace {

using test::C3dSpec;
using test::C3dWriter;

C3dSpec twoPoints() {
    C3dSpec s;
    s.labels = {"HEAD", "CHIN"};
    s.points = 2;
    s.frames = {{10.0f, 20.0f, 30.0f, 1.0f, -5.0f, 0.5f, 2.5f, 1.0f}, {11.0f, 21.0f, 31.0f, 1.0f, 0.0f, 0.0f, 0.0f, -1.0f}};
    return s;
}

class C3dEncodings : public ::testing::TestWithParam<std::pair<int, bool>> {};

TEST_P(C3dEncodings, DecodeToTheSamePositions) {
    C3dSpec spec = twoPoints();
    spec.processor = GetParam().first;
    spec.floats = GetParam().second;
    auto m = parseC3d(C3dWriter(spec).bytes(), "t.c3d");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->labels, (std::vector<std::string>{"HEAD", "CHIN"}));
    EXPECT_EQ(m->frameCount(), 2);
    EXPECT_FLOAT_EQ(static_cast<float>(m->rateHz), 100.0f);
    EXPECT_EQ(m->units, "mm");
    const double tolerance = spec.floats ? 1e-6 : spec.scale / 2;
    EXPECT_NEAR(m->positions(0, 0), 10.0, tolerance);
    EXPECT_NEAR(m->positions(1, 2), 31.0, tolerance);
    EXPECT_NEAR(m->positions(0, 3), -5.0, tolerance);
    EXPECT_NEAR(m->positions(0, 5), 2.5, tolerance);
    EXPECT_TRUE(m->missing(1, 1));  // negative residual
    EXPECT_FALSE(m->missing(0, 1));
}

INSTANTIATE_TEST_SUITE_P(Processors, C3dEncodings,
                         ::testing::Values(std::pair{84, false}, std::pair{84, true}, std::pair{85, false}, std::pair{85, true}, std::pair{86, false},
                                           std::pair{86, true}));

TEST(C3d, QuirksOfRealFiles) {
    C3dSpec spec = twoPoints();
    spec.labels = {"HEAD", "CHIN", "EXTRA1", "EXTRA2"};  // more labels than points
    spec.descriptionLength = 7;                          // odd description lengths
    auto m = parseC3d(C3dWriter(spec).bytes(), "q.c3d");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->markerCount(), 2);

    C3dSpec split = twoPoints();
    split.splitLabelsAt = 1;  // CHIN in POINT:LABELS2
    auto m2 = parseC3d(C3dWriter(split).bytes(), "l2.c3d");
    ASSERT_TRUE(m2.ok()) << m2.error().message;
    EXPECT_EQ(m2->labels[1], "CHIN");

    C3dSpec blank = twoPoints();
    blank.labels = {"HEAD", ""};
    auto m3 = parseC3d(C3dWriter(blank).bytes(), "b.c3d");
    ASSERT_TRUE(m3.ok());
    EXPECT_EQ(m3->labels[1], "Point2");
}

TEST(C3d, ShortDataIsReadToTheLastWholeFrameWithAWarning) {
    C3dSpec spec = twoPoints();
    spec.declaredFrames = 5;        // claims 5
    spec.dropDataBytes = 512 - 40;  // holds 2 frames of 16 bytes and half of a third
    auto m = parseC3d(C3dWriter(spec).bytes(), "s.c3d");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->frameCount(), 2);
    ASSERT_EQ(m->warnings.size(), 1u);
    EXPECT_NE(m->warnings[0].find("holds 2 whole frames, the file declares 5"), std::string::npos);
}

TEST(C3d, ErrorsNameTheFileAndProblem) {
    const std::string good = C3dWriter(twoPoints()).bytes();
    const std::pair<std::string, const char*> cases[] = {
        {good.substr(0, 300), "x.c3d: truncated C3D header"},
        {good.substr(0, 600), "x.c3d: truncated parameter section"},
        {std::string(512, 'x') + good.substr(512), "x.c3d: not a C3D file"},
        {good.substr(0, 3 * 512), "x.c3d: no whole frame of point data"},
        {"", "x.c3d: truncated C3D header"},
    };
    for (const auto& [bytes, message] : cases) {
        auto m = parseC3d(bytes, "x.c3d");
        ASSERT_FALSE(m.ok()) << message;
        EXPECT_NE(m.error().message.find(message), std::string::npos) << m.error().message;
    }
    C3dSpec zero = twoPoints();
    zero.rate = 0.0f;
    auto noRate = parseC3d(C3dWriter(zero).bytes(), "r.c3d");
    ASSERT_FALSE(noRate.ok());
    EXPECT_NE(noRate.error().message.find("zero frame rate"), std::string::npos);
    C3dSpec twice = twoPoints();
    twice.labels = {"HEAD", "HEAD"};
    auto duplicate = parseC3d(C3dWriter(twice).bytes(), "d.c3d");
    ASSERT_FALSE(duplicate.ok());
    EXPECT_NE(duplicate.error().message.find("duplicate point label 'HEAD'"), std::string::npos);
}

// The real samples: c3d.org's Sample01 in six encodings must agree.
const std::string kSamples = FACEDRIVE_SHARED_DATA "/c3d_samples/";

TEST(C3dSamples, SixEncodingsOfSample01Agree) {
    if (!std::filesystem::exists(kSamples + "Eb015pr.c3d")) GTEST_SKIP() << "no " << kSamples << " (shared data is not in a user's clone)";
    auto reference = readC3d(kSamples + "Eb015pr.c3d");
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    EXPECT_EQ(reference->markerCount(), 26);
    EXPECT_EQ(reference->frameCount(), 450);
    EXPECT_DOUBLE_EQ(reference->rateHz, 50.0);
    EXPECT_EQ(reference->units, "mm");
    EXPECT_EQ(reference->missingCount(), 226);
    for (const char* name : {"Eb015pi", "Eb015vr", "Eb015vi", "Eb015sr", "Eb015si"}) {
        auto m = readC3d(kSamples + name + ".c3d");
        ASSERT_TRUE(m.ok()) << m.error().message;
        ASSERT_EQ(m->labels, reference->labels) << name;
        ASSERT_EQ(m->positions.rows(), reference->positions.rows());
        const bool integer = std::string(name).back() == 'i';
        for (Eigen::Index k = 0; k < m->positions.rows(); ++k)
            for (Eigen::Index c = 0; c < m->positions.cols(); ++c) {
                const double a = m->positions(k, c), b = reference->positions(k, c);
                ASSERT_EQ(std::isnan(a), std::isnan(b)) << name << " frame " << k;
                if (!std::isnan(a)) ASSERT_NEAR(a, b, integer ? 0.0834 / 2 + 1e-6 : 1e-9) << name << " frame " << k << " column " << c;
            }
    }
}

TEST(C3dSamples, AllInvalidFileReadsAsAllMissing) {
    if (!std::filesystem::exists(kSamples + "basketball.c3d")) GTEST_SKIP() << "no shared data";
    auto m = readC3d(kSamples + "basketball.c3d");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_GT(m->frameCount(), 0);
    EXPECT_EQ(m->missingCount(), static_cast<long>(m->frameCount()) * m->markerCount());
}

}  // namespace
}  // namespace fd
