// Retargeting (docs/METHOD.md stage 1).
#include <facedrive/capture/retarget.h>

#include <gtest/gtest.h>

#include <facedrive/runtime/rbf_kernels.h>

namespace fd {
namespace {

struct Layout {
    Eigen::MatrixX3d markers;
    Eigen::MatrixXd geodesics;
};

Layout faceLikeLayout(int n) {
    std::srand(5);
    Layout l;
    l.markers = Eigen::MatrixX3d::Random(n, 3);
    l.markers.col(2) *= 0.3;                           // a shallow, face-like cloud
    l.geodesics = 1.1 * pairwiseDistances(l.markers);  // stand-in: a little longer than straight lines
    return l;
}

TEST(Retarget, SpatialWithSourceEqualToTargetIsTheIdentity) {
    const Layout l = faceLikeLayout(20);
    auto r = Retargeter::create(l.markers, l.markers, l.geodesics, {RetargetMode::Spatial, RetargetRadius::PerCenter});
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Eigen::MatrixX3d moved = l.markers + 0.05 * Eigen::MatrixX3d::Random(20, 3);
    EXPECT_LT((r->apply(moved) - moved).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Retarget, SpatialMapsASimilarityExactly) {
    const Layout target = faceLikeLayout(20);
    const Eigen::MatrixX3d source = (1.2 * target.markers).rowwise() + Eigen::RowVector3d(10, -3, 2);
    auto r = Retargeter::create(source, target.markers, target.geodesics, {RetargetMode::Spatial, RetargetRadius::PerCenter});
    ASSERT_TRUE(r.ok());
    const Eigen::MatrixX3d motion = 0.05 * Eigen::MatrixX3d::Random(20, 3);
    const Eigen::MatrixX3d sourceFrame = (1.2 * (target.markers + motion)).rowwise() + Eigen::RowVector3d(10, -3, 2);
    EXPECT_LT((r->apply(sourceFrame) - (target.markers + motion)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Retarget, PaperModeReproducesTheNeutralFrame) {
    const Layout target = faceLikeLayout(15);
    const Eigen::MatrixX3d source = 0.9 * target.markers;
    for (RetargetRadius radius : {RetargetRadius::PerCenter, RetargetRadius::PaperPerRow}) {
        auto r = Retargeter::create(source, target.markers, target.geodesics, {RetargetMode::Paper, radius});
        ASSERT_TRUE(r.ok());
        EXPECT_LT((r->apply(source) - target.markers).cwiseAbs().maxCoeff(), 1e-9);
        // A moved marker moves its target feature.
        Eigen::MatrixX3d frame = source;
        frame(0, 1) += 0.05;
        EXPECT_GT((r->apply(frame) - target.markers).row(0).norm(), 1e-4);
    }
}

TEST(Retarget, NoneIsThePositionsThemselves) {
    const Layout l = faceLikeLayout(6);
    auto r = Retargeter::create(l.markers, l.markers, l.geodesics, {RetargetMode::None, RetargetRadius::PerCenter});
    ASSERT_TRUE(r.ok());
    const Eigen::MatrixX3d moved = 2.0 * l.markers;
    EXPECT_EQ(r->apply(moved), moved);
}

TEST(Retarget, CoincidentNeutralMarkersAreAnError) {
    Layout l = faceLikeLayout(6);
    l.markers.row(5) = l.markers.row(2);
    auto r = Retargeter::create(l.markers, l.markers, l.geodesics, {RetargetMode::Spatial, RetargetRadius::PerCenter});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("coincide"), std::string::npos);
}

}  // namespace
}  // namespace fd
