// RBF systems: exact interpolation, subsets, singular input.
#include <facedrive/core/missing_samples.h>
#include <facedrive/precompute/rbf_system.h>

#include <gtest/gtest.h>

namespace fd {
namespace {

Eigen::MatrixX3d somePoints(int n) {
    std::srand(11);
    return Eigen::MatrixX3d::Random(n, 3);
}

TEST(RbfSystem, InterpolatesItsCenters) {
    const Eigen::MatrixX3d centers = somePoints(30);
    const Eigen::MatrixXd d = pairwiseDistances(centers);
    for (RadialKernel kernel : {RadialKernel::Multiquadric, RadialKernel::InverseMultiquadric}) {
        auto system = RbfSystem::create(d, nearestNeighborRadii(d), kernel);
        ASSERT_TRUE(system.ok());
        const Eigen::MatrixX3d values = Eigen::MatrixX3d::Random(30, 3);
        const Eigen::MatrixX3d c = system->solveSubset(values).value();
        Eigen::MatrixX3d reproduced = Eigen::MatrixX3d::Zero(30, 3);
        for (int i = 0; i < 30; ++i)
            for (int j = 0; j < 30; ++j) reproduced.row(i) += c.row(j) * evaluateKernel(kernel, d(i, j), system->radii()[j]);
        EXPECT_LT((reproduced - values).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(RbfSystem, RadiusIsTheNearestOtherCenter) {
    Eigen::MatrixX3d p(3, 3);
    p << 0, 0, 0, 1, 0, 0, 0, 3, 0;
    const Eigen::VectorXd r = nearestNeighborRadii(pairwiseDistances(p));
    EXPECT_DOUBLE_EQ(r[0], 1.0);
    EXPECT_DOUBLE_EQ(r[1], 1.0);
    EXPECT_DOUBLE_EQ(r[2], 3.0);
}

TEST(RbfSystem, SubsetSolveLeavesMissingCentersOut) {
    const Eigen::MatrixX3d centers = somePoints(12);
    const Eigen::MatrixXd d = pairwiseDistances(centers);
    auto system = RbfSystem::create(d, nearestNeighborRadii(d), RadialKernel::Multiquadric);
    ASSERT_TRUE(system.ok());
    Eigen::MatrixX3d values = Eigen::MatrixX3d::Random(12, 3);
    values.row(3).setConstant(kMissing);
    values.row(7).setConstant(kMissing);
    const std::vector<bool> present = presentRows(values);
    for (int repeat = 0; repeat < 2; ++repeat) {  // the second call uses the cached factorisation
        auto c = system->solveSubset(values);
        ASSERT_TRUE(c.ok());
        EXPECT_EQ(c->row(3).norm(), 0.0);
        EXPECT_EQ(c->row(7).norm(), 0.0);
        for (int i = 0; i < 12; ++i) {
            if (!present[i]) continue;
            Eigen::RowVector3d v = Eigen::RowVector3d::Zero();
            for (int j = 0; j < 12; ++j) v += c->row(j) * multiquadric(d(i, j), system->radii()[j]);
            EXPECT_LT((v - values.row(i)).norm(), 1e-9);
        }
    }
}

TEST(RbfSystem, CoincidentCentersAreSingular) {
    Eigen::MatrixX3d p = somePoints(5);
    p.row(4) = p.row(1);
    const Eigen::MatrixXd d = pairwiseDistances(p);
    auto system = RbfSystem::create(d, nearestNeighborRadii(d), RadialKernel::Multiquadric);
    ASSERT_FALSE(system.ok());
    EXPECT_EQ(system.error().code, ErrorCode::Singular);
}

}  // namespace
}  // namespace fd
