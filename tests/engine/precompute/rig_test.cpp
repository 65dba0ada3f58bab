// Rig::build validation and tables.
#include <facedrive/precompute/rig.h>

#include <gtest/gtest.h>

#include "support/test_rigs.h"

namespace fd {
namespace {

TEST(Rig, RejectsBadFeatureSets) {
    const Mesh mesh = test::makeCurvedPatch(10);
    struct Case {
        std::vector<FeaturePoint> features;
        const char* message;
    } cases[] = {
        {{{"A", 3}}, "at least 2 feature points"},
        {{{"A", 3}, {"B", 500}}, "feature 'B': vertex 500 out of range"},
        {{{"A", 3}, {"B", -1}}, "feature 'B': vertex -1 out of range"},
        {{{"A", 3}, {"B", 3}}, "features 'A' and 'B' are both on vertex 3 (duplicate feature points)"},
        {{{"A", 3}, {"A", 4}}, "feature 'A' is defined twice"},
    };
    for (const auto& c : cases) {
        auto rig = Rig::build(mesh, c.features);
        ASSERT_FALSE(rig.ok());
        EXPECT_NE(rig.error().message.find(c.message), std::string::npos) << rig.error().message;
    }
}

TEST(Rig, RejectsCoincidentFeaturePoints) {
    Mesh mesh = test::makeCurvedPatch(10);
    // Two distinct vertices at one place (a welded seam that was not welded).
    mesh.vertices.row(20) = mesh.vertices.row(21);
    auto rig = Rig::build(mesh, {{"A", 20}, {"B", 21}, {"C", 60}});
    ASSERT_FALSE(rig.ok());
    EXPECT_NE(rig.error().message.find("features 'A' and 'B' coincide in space"), std::string::npos) << rig.error().message;
}

TEST(Rig, TablesMatchThePrecompute) {
    const Mesh mesh = test::makeCurvedPatch(12);
    auto rig = Rig::build(mesh, test::scatteredFeatures(mesh, 8));
    ASSERT_TRUE(rig.ok());
    const RigTables& t = rig->runtime.tables;
    EXPECT_EQ(t.vertexCount, mesh.vertexCount());
    EXPECT_EQ(t.featureCount, 8);
    EXPECT_EQ(t.grbfDistance.size(), static_cast<size_t>(mesh.vertexCount()) * 8);
    EXPECT_FLOAT_EQ(t.grbfDistance[5 * 8 + 3], static_cast<float>(rig->geodesics(5, 3)));
    // r_j: the distance from feature j to its nearest other feature.
    const Eigen::MatrixXd distances = pairwiseDistances(rig->runtime.featureRest);
    EXPECT_FLOAT_EQ(t.globalRadiusSquared[2], static_cast<float>(std::pow(nearestNeighborRadii(distances)[2], 2)));
    EXPECT_EQ(rig->runtime.featureIndex("F3"), 3);
    EXPECT_EQ(rig->runtime.featureIndex("nope"), -1);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(rig->geodesics(rig->runtime.features[i].vertex, i), 0.0, 1e-12);
    EXPECT_TRUE(rig->runtime.supports(DeformationMethod::Grbf) && rig->runtime.supports(DeformationMethod::Biharmonic));
}

}  // namespace
}  // namespace fd
