// Kabsch alignment.
#include <Eigen/Geometry>
#include <facedrive/numerics/rigid_alignment.h>

#include <gtest/gtest.h>

namespace fd {
namespace {

TEST(RigidAlignment, RecoversAKnownRotationAndTranslation) {
    std::srand(3);
    const Eigen::MatrixX3d from = Eigen::MatrixX3d::Random(6, 3);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(0.5, -2, 7);
    const Eigen::MatrixX3d to = (from * R.transpose()).rowwise() + t.transpose();
    auto fit = kabsch(from, to);
    ASSERT_TRUE(fit.ok());
    EXPECT_LT((fit->rotation - R).norm(), 1e-12);
    EXPECT_LT((fit->translation - t).norm(), 1e-12);
}

TEST(RigidAlignment, NeverReturnsAReflection) {
    Eigen::MatrixX3d from(4, 3);
    from << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
    Eigen::MatrixX3d mirrored = from;
    mirrored.col(2) *= -1.0;
    auto fit = kabsch(from, mirrored);
    ASSERT_TRUE(fit.ok());
    EXPECT_NEAR(fit->rotation.determinant(), 1.0, 1e-12);
}

TEST(RigidAlignment, RejectsTooFewOrCollinearPoints) {
    Eigen::MatrixX3d two(2, 3), line(4, 3);
    two << 0, 0, 0, 1, 0, 0;
    line << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;
    EXPECT_FALSE(kabsch(two, two).ok());
    auto collinear = kabsch(line, line);
    ASSERT_FALSE(collinear.ok());
    EXPECT_NE(collinear.error().message.find("collinear"), std::string::npos);
}

}  // namespace
}  // namespace fd
