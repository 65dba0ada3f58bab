// Stabilisation with the face's own shapes: markers that move with the face (no truly
// rigid one) on a head that turns, and the head's pose taken out exactly once the shapes
// explain the expression; a basis that cannot explain it changes nothing.
#include <facedrive/capture/capture_stream.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include <Eigen/Geometry>

#include <facedrive/toolkit/demo_basis.h>
#include "support/test_rigs.h"

namespace fd {
namespace {

constexpr int kShapes = 4;

/// Bumps as local as a face's shapes (a broad one is nearly a translation: no pose could be
/// told from it).
BlendshapeSet localShapes(const Mesh& mesh, int shapes) { return toolkit::makeDemoBasis(mesh, shapes, 0.12); }

/// The rig's features expressed by weights `w` and posed by a turn and a shift.
Eigen::MatrixX3d posedFrame(const RigRuntime& rig, const Eigen::VectorXd& w, double angle) {
    const Eigen::VectorXd moved = rig.blendshapes.featureDeltas * w;
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
    Eigen::MatrixX3d p(rig.featureCount(), 3);
    for (int i = 0; i < rig.featureCount(); ++i) {
        const Eigen::Vector3d expressed = rig.featureRest.row(i).transpose() + moved.segment<3>(3 * i);
        p.row(i) = (turn * expressed + Eigen::Vector3d(0.05, -0.02, 0.1)).transpose();
    }
    return p;
}

/// The worst distance of the stabilised features from the expressed ones in the head's frame.
double stabilisedError(const RigRuntime& rig, const RigRuntime& expressing, const Eigen::VectorXd& w) {
    // The four features the expression moves least (as a take's least moving markers are
    // chosen): they still move with the face.
    const Eigen::VectorXd moved = expressing.blendshapes.featureDeltas * w;
    std::vector<int> stabilizers(expressing.featureCount());
    std::iota(stabilizers.begin(), stabilizers.end(), 0);
    std::sort(stabilizers.begin(), stabilizers.end(), [&](int a, int b) { return moved.segment<3>(3 * a).norm() < moved.segment<3>(3 * b).norm(); });
    stabilizers.resize(4);
    RetargetOptions asIs;
    asIs.mode = RetargetMode::None;
    auto stream = CaptureStream::create(rig, rig.featureRest, stabilizers, asIs, "the rest");
    EXPECT_TRUE(stream.ok()) << stream.error().message;
    auto target = stream->apply(posedFrame(expressing, w, 0.2));
    EXPECT_TRUE(target.ok()) << target.error().message;
    const Eigen::MatrixX3d truth = posedFrame(expressing, w, 0.0) - (posedFrame(expressing, Eigen::VectorXd::Zero(kShapes), 0.0) - expressing.featureRest);
    return (*target - truth).rowwise().norm().maxCoeff();
}

TEST(CaptureStream, TheFacesOwnShapesTakeTheHeadsPoseOutExactly) {
    const Mesh mesh = test::makeCurvedPatch(24);
    const BlendshapeSet basis = localShapes(mesh, kShapes);
    const auto features = test::scatteredFeatures(mesh, 40);
    const RigRuntime withShapes = test::buildRuntime(mesh, features, {}, &basis);
    const RigRuntime withoutShapes = test::buildRuntime(mesh, features);
    Eigen::VectorXd w(kShapes);
    w << 0.8, 0.1, 0.5, 0.3;
    const double rigidOnly = stabilisedError(withoutShapes, withShapes, w);
    const double withTheShapes = stabilisedError(withShapes, withShapes, w);
    EXPECT_GT(rigidOnly, 1e-3) << "the stabilisers' own motion tilts a rigid fit";
    EXPECT_LT(withTheShapes, 1e-4 * rigidOnly) << "the shapes explain it: the pose comes out exactly (to their alternations' convergence)";

    // Shapes that cannot explain the motion (others than made it): the rigid fit as it was.
    BlendshapeSet other = localShapes(mesh, 2 * kShapes);
    other.deltas.erase(other.deltas.begin(), other.deltas.begin() + kShapes), other.names.erase(other.names.begin(), other.names.begin() + kShapes);
    const RigRuntime withOthers = test::buildRuntime(mesh, features, {}, &other);
    EXPECT_NEAR(stabilisedError(withOthers, withShapes, w), rigidOnly, 1e-9);
}

}  // namespace
}  // namespace fd
