// The One-Euro filter against its analytic responses.
#include <facedrive/capture/one_euro_filter.h>

#include <gtest/gtest.h>

#include <cmath>

namespace fd {
namespace {

TEST(OneEuroFilter, WithoutBetaAStepFollowsTheFirstOrderLowPass) {
    const double dt = 1.0 / 60, cutoff = 2.0;
    OneEuroFilter filter(1, {cutoff, 0.0, 1.0});
    Eigen::MatrixX3d x = Eigen::MatrixX3d::Zero(1, 3);
    filter.apply(x, dt);  // the first sample is taken as it is
    const double alpha = 1.0 / (1.0 + 1.0 / (2 * M_PI * cutoff) / dt);
    for (int k = 1; k <= 30; ++k) {
        x.setConstant(1.0);
        filter.apply(x, dt);
        EXPECT_NEAR(x(0, 1), 1.0 - std::pow(1.0 - alpha, k), 1e-12) << "frame " << k;
    }
}

TEST(OneEuroFilter, AStillMarkerStaysAndALostOneKeepsItsState) {
    OneEuroFilter filter(2, {1.0, 0.5, 1.0});
    Eigen::MatrixX3d x(2, 3);
    x << 1, 2, 3, 4, 5, 6;
    for (int k = 0; k < 5; ++k) {
        Eigen::MatrixX3d y = x;
        if (k == 2) y.row(1).setConstant(std::nan(""));
        filter.apply(y, 0.01);
        EXPECT_EQ(y.row(0), x.row(0));
        if (k == 2) EXPECT_TRUE(y.row(1).hasNaN());
        else EXPECT_TRUE(y.row(1).isApprox(x.row(1), 1e-15));
    }
}

TEST(OneEuroFilter, BetaCutsTheLagOfAFastMarker) {
    const double dt = 1.0 / 120;
    OneEuroFilter slow(1, {1.0, 0.0, 1.0}), fast(1, {1.0, 2.0, 1.0});
    double lagSlow = 0, lagFast = 0;
    for (int k = 0; k < 120; ++k) {
        const double truth = 50.0 * k * dt;  // 50 units/s
        Eigen::MatrixX3d a = Eigen::MatrixX3d::Constant(1, 3, truth), b = a;
        slow.apply(a, dt);
        fast.apply(b, dt);
        lagSlow = truth - a(0, 0), lagFast = truth - b(0, 0);
    }
    EXPECT_GT(lagSlow, 5.0);
    EXPECT_LT(lagFast, 0.1 * lagSlow);
}

}  // namespace
}  // namespace fd
