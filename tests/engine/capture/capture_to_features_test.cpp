// Gap filling, stabilisation and retargeting from a capture.
#include <facedrive/capture/capture_to_features.h>
#include <facedrive/core/missing_samples.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <Eigen/Geometry>

#include <facedrive/capture/gap_filling.h>
#include <facedrive/capture/live_capture.h>
#include <facedrive/numerics/rigid_alignment.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/toolkit/demo_face.h>

namespace fd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(GapFilling, ShortGapsFollowTheMotionLongOnesStayMissing) {
    MarkerSet m;
    m.labels = {"A"};
    m.positions.resize(30, 3);
    for (int k = 0; k < 30; ++k) m.positions.row(k) << 0.1 * k, 2.0 - 0.05 * k, 1.0;  // uniform motion
    for (int k : {5, 6, 7}) m.positions.row(k).setConstant(kNaN);                     // short gap
    for (int k = 12; k < 24; ++k) m.positions.row(k).setConstant(kNaN);               // long gap
    m.positions.row(29).setConstant(kNaN);                                            // at the end
    const GapReport report = fillShortGaps(m, 5);
    EXPECT_EQ(report.filledSamples, 3);
    EXPECT_EQ(report.missingSamples, 13);
    for (int k : {5, 6, 7}) EXPECT_NEAR(m.positions(k, 0), 0.1 * k, 1e-12);  // Hermite reproduces uniform motion
    for (int k : {12, 23, 29}) EXPECT_TRUE(m.missing(k, 0));
}

struct DemoSetup {
    toolkit::DemoFace face = toolkit::makeDemoFace(30);
    RigRuntime rig = std::move(Rig::build(face.mesh, face.features).value().runtime);
    MarkerSet capture = toolkit::makeDemoCapture(face, 20);
    std::vector<int> match = std::move(matchMarkersToFeatures(rig, capture, "demo").value());
    CaptureOptions options() const {
        CaptureOptions o;
        for (const auto& name : face.stabilize) o.stabilizeMarkers.push_back(capture.markerIndex(name));
        return o;
    }
};

TEST(CaptureToFeatures, StabilizationRemovesAKnownHeadMotionExactly) {
    DemoSetup d;
    MarkerSet moved = d.capture;
    for (int k = 0; k < moved.frameCount(); ++k) {
        const RigidTransform head{Eigen::AngleAxisd(0.15 * std::sin(0.3 * k), Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix(),
                                  Eigen::Vector3d(0.5 * k, -0.2 * k, 1.0)};
        for (int i = 0; i < moved.markerCount(); ++i) moved.positions.block<1, 3>(k, 3 * i) = head.apply(d.capture.positions.block<1, 3>(k, 3 * i));
    }
    // The demo's forehead, temple and nose-bridge features do not move, so the head's
    // motion is exactly recoverable from them.
    auto still = captureToFeatures(d.rig, d.capture, d.match, d.options(), "still");
    auto shaken = captureToFeatures(d.rig, moved, d.match, d.options(), "moved");
    ASSERT_TRUE(still.ok() && shaken.ok());
    for (int k = 0; k < still->frameCount(); ++k) EXPECT_LT((still->positions[k] - shaken->positions[k]).cwiseAbs().maxCoeff(), 1e-9) << "frame " << k;
}

TEST(CaptureToFeatures, SpatialRetargetingOfTheFacesOwnMotionReproducesIt) {
    // Markers recorded on the target face itself (no transform): retargeting is the identity.
    DemoSetup d;
    MarkerSet own = d.capture;
    for (int k = 0; k < own.frameCount(); ++k) {
        const Eigen::MatrixX3d s = toolkit::demoFeatureMotion(d.face, k / 19.0);
        for (int i = 0; i < d.rig.featureCount(); ++i) own.positions.block<1, 3>(k, 3 * i) = d.rig.featureRest.row(i) + s.row(i);
    }
    auto frames = captureToFeatures(d.rig, own, d.match, {}, "own");
    ASSERT_TRUE(frames.ok());
    for (int k = 0; k < frames->frameCount(); ++k)
        EXPECT_LT((frames->positions[k] - (d.rig.featureRest + toolkit::demoFeatureMotion(d.face, k / 19.0))).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(CaptureToFeatures, LongGapsMarkTheFeatureMissing) {
    DemoSetup d;
    MarkerSet gappy = d.capture;
    for (int k = 3; k < 15; ++k) gappy.positions.block<1, 3>(k, 3 * d.match[20]).setConstant(kNaN);
    CaptureOptions o = d.options();
    o.maxGapFrames = 4;
    auto frames = captureToFeatures(d.rig, gappy, d.match, o, "gappy");
    ASSERT_TRUE(frames.ok());
    EXPECT_EQ(frames->gaps.missingSamples, 12);
    EXPECT_FALSE(isMissing(frames->positions[2].row(20)));
    EXPECT_TRUE(isMissing(frames->positions[3].row(20)));
    EXPECT_TRUE(isMissing(frames->positions[14].row(20)));
    EXPECT_FALSE(isMissing(frames->positions[15].row(20)));
}

TEST(CaptureToFeatures, AFrameWithTooFewStabilizationMarkersKeepsThePoseBefore) {
    // The head moves every frame; frame 7 is frame 6 again with all but 2 stabilisers lost:
    // with frame 6's pose it is frame 6's face, and frame 8 has its own pose again.
    DemoSetup d;
    MarkerSet moved = d.capture;
    for (int k = 0; k < moved.frameCount(); ++k) {
        const RigidTransform head{Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d(0.3, 1, 0).normalized()).toRotationMatrix(), Eigen::Vector3d(0.4 * k, 0, 0)};
        for (int i = 0; i < moved.markerCount(); ++i) moved.positions.block<1, 3>(k, 3 * i) = head.apply(d.capture.positions.block<1, 3>(k, 3 * i));
    }
    moved.positions.row(7) = moved.positions.row(6);
    moved.positions = moved.positions.cast<float>().cast<double>();  // as a live stream carries it
    const auto o = d.options();
    for (size_t s = 0; s + 2 < o.stabilizeMarkers.size(); ++s) moved.positions.block<1, 3>(7, 3 * o.stabilizeMarkers[s]).setConstant(kNaN);
    auto frames = captureToFeatures(d.rig, moved, d.match, o, "gappy.csv");
    auto still = captureToFeatures(d.rig, d.capture, d.match, o, "still");
    ASSERT_TRUE(frames.ok() && still.ok()) << (frames ? still.error().message : frames.error().message);
    EXPECT_EQ(frames->heldPoseFrames, 1);
    int compared = 0;
    for (int i = 0; i < d.rig.featureCount(); ++i) {
        if (isMissing(frames->positions[7].row(i))) continue;
        EXPECT_LT((frames->positions[7].row(i) - frames->positions[6].row(i)).norm(), 1e-9) << "feature " << i;
        ++compared;
    }
    EXPECT_GT(compared, d.rig.featureCount() / 2);
    EXPECT_LT((frames->positions[8] - still->positions[8]).cwiseAbs().maxCoeff(), 1e-4);  // float32 input: its rounding, retargeted

    // Live, frame by frame, the same.
    LiveCaptureOptions live;
    for (const FeaturePoint& f : d.rig.features) live.columns.push_back(f.name);
    for (int m : o.stabilizeMarkers) live.stabilizers.push_back(static_cast<int>(std::find(d.match.begin(), d.match.end(), m) - d.match.begin()));
    live.maxGapFrames = 0;
    live.clean.mode = CleaningMode::None;
    LiveCapture capture(d.rig, live);
    Eigen::MatrixX3d target;
    for (int k = 0; k < moved.frameCount(); ++k) {
        MarkerFrame frame{k, {}};
        for (int m : d.match)
            frame.markers.push_back(
                {moved.labels[m], float(moved.positions(k, 3 * m)), float(moved.positions(k, 3 * m + 1)), float(moved.positions(k, 3 * m + 2))});
        auto applied = capture.apply(frame, target);
        ASSERT_TRUE(applied.ok() && *applied) << "frame " << k;
        for (int i = 0; i < d.rig.featureCount(); ++i)
            if (!isMissing(target.row(i))) EXPECT_LT((target.row(i) - frames->positions[k].row(i)).norm(), 1e-9) << "frame " << k << " feature " << i;
    }
    EXPECT_EQ(capture.heldPoseFrames(), 1);
}

TEST(CaptureToFeatures, ANeutralFrameWithTooFewStabilizationMarkersIsAnError) {
    DemoSetup d;
    MarkerSet gappy = d.capture;
    auto o = d.options();
    o.neutralFrame = 7;
    for (size_t s = 0; s + 2 < o.stabilizeMarkers.size(); ++s) gappy.positions.block<1, 3>(7, 3 * o.stabilizeMarkers[s]).setConstant(kNaN);
    auto frames = captureToFeatures(d.rig, gappy, d.match, o, "gappy.csv");
    ASSERT_FALSE(frames.ok());
    EXPECT_NE(frames.error().message.find("gappy.csv: the neutral frame 7: only 2 of the stabilisation markers present"), std::string::npos)
        << frames.error().message;
}

}  // namespace
}  // namespace fd
