// From 2D landmarks to 3D features: exact projections of a known head pose and expression
// give that pose, those weights and the expression's feature positions back.
#include <facedrive/capture/landmark_lifting.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace fd {
namespace {

/// A head of 68 landmarks on a face-sized cap (about 16 units across, +Z out of the face),
/// with a basis of `shapes` random expressions that leave the nose and eye corners still.
RigRuntime landmarkHead(int shapes) {
    RigRuntime rig;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto& names = faceLandmarkNames();
    rig.featureRest.resize(kFaceLandmarkCount, 3);
    for (int i = 0; i < kFaceLandmarkCount; ++i) {
        const double x = 7.0 * u(random), y = 8.0 * u(random);
        rig.featureRest.row(i) << x, y, 10.0 - 0.04 * (x * x + y * y);
        rig.features.push_back({names[i], i});
    }
    if (shapes > 0) {
        rig.blendshapes.featureDeltas.resize(3 * kFaceLandmarkCount, shapes);
        for (int k = 0; k < shapes; ++k) {
            rig.blendshapes.names.push_back("shape" + std::to_string(k));
            for (int i = 0; i < kFaceLandmarkCount; ++i) {
                const bool still = names[i].rfind("nose_", 0) == 0 || names[i] == "right_eye_0" || names[i] == "right_eye_3" || names[i] == "left_eye_0" ||
                                   names[i] == "left_eye_3";
                for (int c = 0; c < 3; ++c) rig.blendshapes.featureDeltas(3 * i + c, k) = still ? 0.0 : 1.5 * u(random);
            }
        }
        rig.blendshapes.finish();
    }
    return rig;
}

Eigen::Isometry3d headPose(double yawDegrees, double pitchDegrees, const Eigen::Vector3d& t) {
    const double d = std::numbers::pi / 180.0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() =
        (Eigen::AngleAxisd(yawDegrees * d, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(pitchDegrees * d, Eigen::Vector3d::UnitX())).toRotationMatrix();
    pose.translation() = t;
    return pose;
}

/// The track a camera of `fov` degrees sees of `rig` at `poses` with `weights` (frames x K).
LandmarkTrack projected(const RigRuntime& rig, const std::vector<Eigen::Isometry3d>& poses, const Eigen::MatrixXd& weights, double fov) {
    LandmarkTrack track;
    track.labels = faceLandmarkNames();
    track.width = 640, track.height = 480;
    const PinholeCamera camera = PinholeCamera::fromFov(fov, track.width, track.height);
    track.points.resize(static_cast<Eigen::Index>(poses.size()), 2 * kFaceLandmarkCount);
    for (size_t k = 0; k < poses.size(); ++k) {
        track.times.push_back(k / 30.0);
        for (int i = 0; i < kFaceLandmarkCount; ++i) {
            Eigen::Vector3d p = rig.featureRest.row(i).transpose();
            if (!rig.blendshapes.empty()) p += rig.blendshapes.featureDeltas.middleRows(3 * i, 3) * weights.row(static_cast<Eigen::Index>(k)).transpose();
            track.points.block<1, 2>(static_cast<Eigen::Index>(k), 2 * i) = camera.project(poses[k] * p).transpose();
        }
    }
    track.rateHz = 30.0;
    return track;
}

TEST(PinholeCamera, ProjectsAndBackProjectsWithTheRenderersConventions) {
    const PinholeCamera c = PinholeCamera::fromFov(90.0, 200, 100);
    EXPECT_NEAR(c.focal, 50.0, 1e-12);  // half the height over tan(45 degrees)
    const Eigen::Vector2d centre = c.project(Eigen::Vector3d(0, 0, -5));
    EXPECT_NEAR(centre.x(), 100.0, 1e-12);
    EXPECT_NEAR(centre.y(), 50.0, 1e-12);
    const Eigen::Vector2d upRight = c.project(Eigen::Vector3d(1, 1, -1));  // +Y is up: a smaller row
    EXPECT_NEAR(upRight.x(), 150.0, 1e-12);
    EXPECT_NEAR(upRight.y(), 0.0, 1e-12);
    const Eigen::Vector3d p(0.3, -0.7, -4.0);
    EXPECT_LT((c.backProject(c.project(p), p.z()) - p).norm(), 1e-12);
    // The Jacobian against central differences.
    Eigen::Matrix<double, 2, 3> numeric;
    for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d h = Eigen::Vector3d::Zero();
        h[a] = 1e-6;
        numeric.col(a) = (c.project(p + h) - c.project(p - h)) / 2e-6;
    }
    EXPECT_LT((numeric - c.jacobian(p)).norm(), 1e-5);
}

TEST(LandmarkLifting, RecoversPoseWeightsAndTheExpressionFromExactProjections) {
    const RigRuntime rig = landmarkHead(5);
    std::vector<Eigen::Isometry3d> poses = {headPose(0, 0, {0.5, -0.3, -70}), headPose(12, -5, {2.0, 1.0, -75}), headPose(-18, 8, {-3.0, 0.5, -65})};
    Eigen::MatrixXd weights(3, 5);
    weights << 0, 0, 0, 0, 0,     //
        0.6, 0.1, 0.0, 0.3, 0.8,  //
        0.2, 0.9, 0.4, 0.0, 0.5;
    LiftOptions options;
    options.fovDegrees = 30.0;
    options.contour = ContourLandmarks::Fixed;
    options.solve.l1 = 0.0, options.solve.l2 = 1e-9;
    options.iterations = 12;
    auto lifted = liftLandmarks(rig, projected(rig, poses, weights, 30.0), options, "exact");
    ASSERT_TRUE(lifted.ok()) << lifted.error().message;
    EXPECT_EQ(lifted->neutralFrame, 0);
    EXPECT_EQ(lifted->framesWithoutFace, 0);
    ASSERT_EQ(lifted->markers.markerCount(), kFaceLandmarkCount);
    for (int k = 0; k < 3; ++k) {
        const Eigen::AngleAxisd rotationError(lifted->poses[k].linear().transpose() * poses[k].linear());
        EXPECT_LT(std::abs(rotationError.angle()), 1e-4) << "frame " << k;
        EXPECT_LT((lifted->poses[k].translation() - poses[k].translation()).norm(), 1e-2) << "frame " << k;
        EXPECT_LT((lifted->weights.row(k) - weights.row(k)).cwiseAbs().maxCoeff(), 1e-3) << "frame " << k << ": " << lifted->weights.row(k);
        EXPECT_LT(lifted->reprojectionPx[k], 1e-3);
        double worst = 0;
        for (int i = 0; i < kFaceLandmarkCount; ++i) {
            const Eigen::Vector3d truth = rig.featureRest.row(i).transpose() + rig.blendshapes.featureDeltas.middleRows(3 * i, 3) * weights.row(k).transpose();
            worst = std::max(worst, (lifted->markers.positions.block<1, 3>(k, 3 * i).transpose() - truth).norm());
        }
        EXPECT_LT(worst, 1e-3) << "frame " << k;  // of a 16-unit face
    }
}

TEST(LandmarkLifting, WithoutABasisTheNeutralShapeTakesThePoseAndFramesWithoutAFaceAreMissing) {
    const RigRuntime rig = landmarkHead(0);
    const std::vector<Eigen::Isometry3d> poses = {headPose(0, 0, {0, 0, -70}), headPose(0, 0, {0, 0, -70}), headPose(15, 5, {1, -1, -72})};
    LandmarkTrack track = projected(rig, poses, Eigen::MatrixXd(), 25.0);
    track.points.row(0).setConstant(std::nan(""));  // a title card: no face
    track.fovDegrees = 25.0;                        // the file's field of view is taken
    auto lifted = liftLandmarks(rig, track, LiftOptions{}, "poses");
    ASSERT_TRUE(lifted.ok()) << lifted.error().message;
    EXPECT_DOUBLE_EQ(lifted->fovDegrees, 25.0);
    EXPECT_EQ(lifted->neutralFrame, 1);  // the first with a face
    EXPECT_EQ(lifted->framesWithoutFace, 1);
    EXPECT_TRUE(lifted->markers.missing(0, 0));
    EXPECT_TRUE(std::isnan(lifted->poses[0].translation().x()));
    // The jaw line is left out by default: its features stay missing.
    const int jaw = lifted->markers.markerIndex("jaw_3"), nose = lifted->markers.markerIndex("nose_base_2");
    ASSERT_GE(jaw, 0);
    EXPECT_TRUE(lifted->markers.missing(2, jaw));
    const Eigen::AngleAxisd rotationError(lifted->poses[2].linear().transpose() * poses[2].linear());
    EXPECT_LT(std::abs(rotationError.angle()), 1e-4);
    EXPECT_LT((lifted->markers.positions.block<1, 3>(2, 3 * nose) - rig.featureRest.row(rig.featureIndex("nose_base_2"))).norm(), 1e-4);
}

TEST(LandmarkLifting, TheNeutralFramesOffsetsAreTakenOffSoItLiftsToTheRest) {
    // A tracker that puts every point 3 px right and 2 px down of the truth (or a person whose
    // face is not the rig's): the neutral frame is the rig's rest, later frames move from it.
    const RigRuntime rig = landmarkHead(3);
    const std::vector<Eigen::Isometry3d> poses = {headPose(5, 0, {0, 0, -70}), headPose(5, 0, {0, 0, -70})};
    Eigen::MatrixXd weights(2, 3);
    weights << 0, 0, 0, 0.5, 0.2, 0.7;
    LandmarkTrack track = projected(rig, poses, weights, 30.0);
    for (int c = 0; c < track.points.cols(); ++c) track.points.col(c).array() += c % 2 == 0 ? 3.0 : 2.0;
    LiftOptions options;
    options.fovDegrees = 30.0;
    options.contour = ContourLandmarks::Fixed;
    options.solve.l1 = 0.0, options.solve.l2 = 1e-9;
    auto lifted = liftLandmarks(rig, track, options, "biased");
    ASSERT_TRUE(lifted.ok()) << lifted.error().message;
    double neutral = 0, moved = 0;
    for (int i = 0; i < kFaceLandmarkCount; ++i) {
        neutral = std::max(neutral, (lifted->markers.positions.block<1, 3>(0, 3 * i) - rig.featureRest.row(i)).norm());
        const Eigen::RowVector3d truth = rig.featureRest.row(i) + (rig.blendshapes.featureDeltas.middleRows(3 * i, 3) * weights.row(1).transpose()).transpose();
        moved = std::max(moved, (lifted->markers.positions.block<1, 3>(1, 3 * i) - truth).norm());
    }
    EXPECT_LT(neutral, 1e-6);
    EXPECT_LT(moved, 0.05);  // the bias is a pose change too (a shift of 3 px is 0.3 units at this depth): within a third of a pixel
}

TEST(LandmarkLifting, RefusesARigWithoutLandmarksAndABadNeutralFrame) {
    RigRuntime markers;
    markers.features = {{"Chin", 0}, {"Nose", 1}};
    markers.featureRest = Eigen::MatrixX3d::Zero(2, 3);
    const RigRuntime head = landmarkHead(0);
    const LandmarkTrack track = projected(head, {headPose(0, 0, {0, 0, -70})}, Eigen::MatrixXd(), 30.0);
    auto none = liftLandmarks(markers, track, {}, "take.csv");
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("rig --video"), std::string::npos) << none.error().message;
    LiftOptions late;
    late.neutralFrame = 5;
    auto past = liftLandmarks(head, track, late, "take.csv");
    ASSERT_FALSE(past.ok());
    EXPECT_EQ(past.error().option, "neutralFrame");
    LiftOptions wide;
    wide.fovDegrees = 175;
    EXPECT_FALSE(liftLandmarks(head, track, wide, "take.csv").ok());
}

}  // namespace
}  // namespace fd
