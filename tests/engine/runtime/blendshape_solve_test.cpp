// The blendshape weights' solve against answers known in advance: exact recovery, the
// bounds' KKT conditions (checked against every active set for a small basis), the
// regularisers' effects, missing features, and the two solvers agreeing.
#include <facedrive/runtime/blendshape_solve.h>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <facedrive/core/missing_samples.h>

namespace fd {
namespace {

/// A random basis of K shapes over n features, mirrored pairs named _L/_R.
BlendshapeBasis randomBasis(int n, int K, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> normal;
    BlendshapeBasis b;
    for (int k = 0; k < K; ++k) b.names.push_back("s" + std::to_string(k / 2) + (k % 2 ? "_R" : "_L"));
    b.featureDeltas.resize(3 * n, K);
    for (Eigen::Index i = 0; i < b.featureDeltas.size(); ++i) b.featureDeltas.data()[i] = normal(random);
    b.finish();
    return b;
}

Eigen::MatrixX3d displacementsOf(const BlendshapeBasis& b, const Eigen::VectorXd& w) {
    const Eigen::VectorXd flat = b.featureDeltas * w;
    Eigen::MatrixX3d s(flat.size() / 3, 3);
    for (Eigen::Index i = 0; i < s.rows(); ++i) s.row(i) = flat.segment<3>(3 * i).transpose();
    return s;
}

BlendshapeSolveOptions noRegularisers() {
    BlendshapeSolveOptions o;
    o.l2 = o.l1 = 0.0;
    return o;
}

Eigen::VectorXd solve(const BlendshapeBasis& b, const Eigen::MatrixX3d& s, const BlendshapeSolveOptions& o, const Eigen::VectorXd& previous = {}) {
    Eigen::VectorXd w;
    BlendshapeScratch scratch;
    EXPECT_TRUE(solveBlendshapeWeights(b, s, o, previous, w, scratch).ok());
    return w;
}

TEST(BlendshapeSolve, RecoversWeightsInsideTheBoxExactly) {
    const BlendshapeBasis b = randomBasis(20, 8, 1);
    Eigen::VectorXd truth(8);
    truth << 0.1, 0.7, 0.0, 1.0, 0.35, 0.9, 0.0, 0.5;
    const Eigen::VectorXd w = solve(b, displacementsOf(b, truth), noRegularisers());
    EXPECT_LT((w - truth).cwiseAbs().maxCoeff(), 1e-7) << w.transpose();
}

// The answer of a box-constrained quadratic program is the one active set whose free
// solution is feasible and whose held shapes' gradients point out of the box: with 6
// shapes all 3^6 sets are tried, and the solver must return that one.
TEST(BlendshapeSolve, MeetsTheBoundsAsTheExhaustiveSolutionDoes) {
    const BlendshapeBasis b = randomBasis(5, 6, 2);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1.5, 2.5);
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd target(6);
        for (int k = 0; k < 6; ++k) target[k] = u(random);  // many outside [0, 1]: the bounds act
        const Eigen::MatrixX3d s = displacementsOf(b, target);
        const Eigen::VectorXd w = solve(b, s, noRegularisers());
        // Exhaustive: every assignment of free / held at 0 / held at 1.
        const Eigen::MatrixXd H = b.gram;
        const Eigen::VectorXd g0 = b.featureDeltas.transpose() * b.featureDeltas * target;  // b = D^T s
        double best = INFINITY;
        Eigen::VectorXd bestW;
        for (int code = 0; code < 729; ++code) {
            Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
            std::vector<int> freeShapes;
            for (int k = 0, c = code; k < 6; ++k, c /= 3)
                if (c % 3 == 2) x[k] = 1.0;
                else if (c % 3 == 0) freeShapes.push_back(k);
            if (!freeShapes.empty()) {
                Eigen::MatrixXd A(freeShapes.size(), freeShapes.size());
                Eigen::VectorXd r(freeShapes.size());
                for (size_t i = 0; i < freeShapes.size(); ++i) {
                    r[i] = g0[freeShapes[i]] - H.row(freeShapes[i]).dot(x);
                    for (size_t j = 0; j < freeShapes.size(); ++j) A(i, j) = H(freeShapes[i], freeShapes[j]);
                }
                const Eigen::VectorXd y = A.ldlt().solve(r);
                for (size_t i = 0; i < freeShapes.size(); ++i) x[freeShapes[i]] = y[i];
            }
            if ((x.array() < -1e-12).any() || (x.array() > 1 + 1e-12).any()) continue;
            const double f = 0.5 * x.dot(H * x) - g0.dot(x);
            if (f < best) best = f, bestW = x;
        }
        EXPECT_LT((w - bestW).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial << ": " << w.transpose() << " against " << bestW.transpose();
    }
}

TEST(BlendshapeSolve, ProjectedGaussSeidelReachesTheSameWeights) {
    const BlendshapeBasis b = randomBasis(30, 12, 4);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(-0.3, 1.3);
    Eigen::VectorXd target(12);
    for (int k = 0; k < 12; ++k) target[k] = u(random);
    BlendshapeSolveOptions o;
    o.maxIterations = 5000;
    const Eigen::VectorXd exact = solve(b, displacementsOf(b, target), o);
    o.solver = BlendshapeSolveOptions::Solver::ProjectedGaussSeidel;
    const Eigen::VectorXd iterated = solve(b, displacementsOf(b, target), o);
    EXPECT_LT((exact - iterated).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(BlendshapeSolve, SparsityKeepsUncalledShapesAtZeroAndRidgeShrinks) {
    const BlendshapeBasis b = randomBasis(20, 8, 6);
    Eigen::VectorXd truth = Eigen::VectorXd::Zero(8);
    truth[2] = 0.6, truth[5] = 0.4;
    const Eigen::MatrixX3d s = displacementsOf(b, truth);
    BlendshapeSolveOptions o = noRegularisers();
    o.l1 = 0.01;
    const Eigen::VectorXd sparse = solve(b, s, o);
    for (int k : {0, 1, 3, 4, 6, 7}) EXPECT_EQ(sparse[k], 0.0) << "shape " << k;
    EXPECT_GT(sparse[2], 0.5);
    o.l1 = 0.0, o.l2 = 1.0;
    const Eigen::VectorXd ridge = solve(b, s, o);
    EXPECT_LT(ridge.norm(), truth.norm());
}

TEST(BlendshapeSolve, TemporalAndSymmetryTermsPullAsTheySay) {
    const BlendshapeBasis b = randomBasis(20, 4, 7);  // s0_L, s0_R, s1_L, s1_R
    ASSERT_EQ(b.mirrorPairs.size(), 2u);
    Eigen::VectorXd truth(4);
    truth << 0.8, 0.2, 0.5, 0.5;
    const Eigen::MatrixX3d s = displacementsOf(b, truth);
    BlendshapeSolveOptions o = noRegularisers();
    o.symmetry = 100.0;
    const Eigen::VectorXd paired = solve(b, s, o);
    EXPECT_LT(std::abs(paired[0] - paired[1]), 0.05) << paired.transpose();  // pulled together
    o.symmetry = 0.0, o.temporal = 100.0;
    const Eigen::VectorXd previous = Eigen::VectorXd::Constant(4, 0.1);
    const Eigen::VectorXd held = solve(b, s, o, previous);
    EXPECT_LT((held - previous).cwiseAbs().maxCoeff(), 0.05) << held.transpose();
}

TEST(BlendshapeSolve, MissingFeaturesAreLeftOutOfTheDataTerm) {
    const BlendshapeBasis b = randomBasis(20, 6, 8);
    Eigen::VectorXd truth(6);
    truth << 0.3, 0.9, 0.1, 0.6, 0.0, 0.45;
    Eigen::MatrixX3d s = displacementsOf(b, truth);
    for (int i : {0, 4, 11}) s.row(i).setConstant(kMissing);  // 17 features of 3 coordinates still determine 6 weights
    const Eigen::VectorXd w = solve(b, s, noRegularisers());
    EXPECT_LT((w - truth).cwiseAbs().maxCoeff(), 1e-7);
    Eigen::MatrixX3d none = Eigen::MatrixX3d::Constant(20, 3, kMissing);  // nothing present: the regularisers alone
    const Eigen::VectorXd still = solve(b, none, BlendshapeSolveOptions{});
    EXPECT_EQ(still.cwiseAbs().maxCoeff(), 0.0);
}

TEST(BlendshapeSolve, RefusesNegativeStrengthsAndMismatchedFrames) {
    const BlendshapeBasis b = randomBasis(10, 3, 9);
    Eigen::VectorXd w;
    BlendshapeScratch scratch;
    BlendshapeSolveOptions o;
    o.l1 = -1;
    EXPECT_FALSE(solveBlendshapeWeights(b, Eigen::MatrixX3d::Zero(10, 3), o, {}, w, scratch).ok());
    EXPECT_FALSE(solveBlendshapeWeights(b, Eigen::MatrixX3d::Zero(9, 3), BlendshapeSolveOptions{}, {}, w, scratch).ok());
}

}  // namespace
}  // namespace fd
