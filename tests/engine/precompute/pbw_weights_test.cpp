// PBW weights (docs/METHOD.md stage 2a) on procedural patches.
#include <facedrive/precompute/pbw_weights.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <facedrive/precompute/rig.h>
#include "support/test_rigs.h"

namespace fd {
namespace {

Rig buildRig(const Mesh& mesh, const std::vector<FeaturePoint>& features, PbwWeightReading reading) {
    RigOptions options;
    options.pbw.reading = reading;
    return test::buildRig(mesh, features, options);
}

TEST(PbwWeights, LieInUnitIntervalWithDominantFirst) {
    const Mesh mesh = test::makeCurvedPatch(30);
    for (PbwWeightReading reading : {PbwWeightReading::Cos, PbwWeightReading::Sin}) {
        const Rig rig = buildRig(mesh, test::scatteredFeatures(mesh, 20), reading);
        const std::vector<int> dominant = dominantFeatures(rig.geodesics);
        int withTwoNeighbors = 0;
        for (int p = 0; p < mesh.vertexCount(); ++p) {
            EXPECT_EQ(rig.pbw.feature[p][0], dominant[p]);
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(rig.pbw.weight[p][k], 0.0);
                EXPECT_LE(rig.pbw.weight[p][k], 1.0);
                if (rig.pbw.feature[p][k] < 0) EXPECT_EQ(rig.pbw.weight[p][k], 0.0);
            }
            withTwoNeighbors += rig.pbw.feature[p][2] >= 0;
        }
        EXPECT_GT(withTwoNeighbors, mesh.vertexCount() / 4);  // the three-feature case is exercised
    }
}

TEST(PbwWeights, CosReadingGivesDominantWeightOneOnItself) {
    const Mesh mesh = test::makeCurvedPatch(20);
    const Rig rig = buildRig(mesh, test::scatteredFeatures(mesh, 10), PbwWeightReading::Cos);
    for (int i = 0; i < rig.runtime.featureCount(); ++i) {
        const int v = rig.runtime.features[i].vertex;
        EXPECT_EQ(rig.pbw.feature[v][0], i);
        EXPECT_EQ(rig.pbw.weight[v][0], 1.0);
        EXPECT_EQ(rig.pbw.feature[v][1], -1);  // on a feature: F1 alone
    }
}

TEST(PbwWeights, MatchesTheFormulaAtAVertex) {
    // Hand-check one vertex against eq. 5-7 in the cos reading.
    const Mesh mesh = test::makeCurvedPatch(20);
    const Rig rig = buildRig(mesh, test::scatteredFeatures(mesh, 10), PbwWeightReading::Cos);
    for (int p = 0; p < mesh.vertexCount(); ++p) {
        if (rig.pbw.feature[p][2] < 0) continue;
        const int f1 = rig.pbw.feature[p][0], f2 = rig.pbw.feature[p][1], f3 = rig.pbw.feature[p][2];
        const Eigen::Vector3d P = mesh.vertices.row(p), m1 = rig.runtime.featureRest.row(f1), m2 = rig.runtime.featureRest.row(f2),
                              m3 = rig.runtime.featureRest.row(f3);
        auto cosAngle = [&](const Eigen::Vector3d& m) { return (P - m1).dot(m - m1) / ((P - m1).norm() * (m - m1).norm()); };
        const double d = 0.5 * ((m2 - m1).norm() * cosAngle(m2) + (m3 - m1).norm() * cosAngle(m3));
        const double expected2 = std::cos(0.5 * std::numbers::pi * std::min(1.0, rig.geodesics(p, f2) / d));
        EXPECT_NEAR(rig.pbw.weight[p][1], expected2, 1e-12);
        EXPECT_LE(std::acos(cosAngle(m2)), std::acos(cosAngle(m3)) + 1e-12);  // F2 has the smaller angle
        return;
    }
    FAIL() << "no vertex with two kept neighbours";
}

TEST(PbwWeights, CellsAcrossAMouthAreNotNeighbors) {
    const auto patch = test::makeMouthPatch();
    const Rig rig = buildRig(patch.mesh, patch.features, PbwWeightReading::Cos);
    const auto cells = neighboringCells(patch.mesh, dominantFeatures(rig.geodesics), rig.runtime.featureCount());
    for (int upper : patch.upperLipFeatures)
        for (int lower : patch.lowerLipFeatures)
            EXPECT_EQ(std::count(cells[upper].begin(), cells[upper].end(), lower), 0)
                << rig.runtime.features[upper].name << " ~ " << rig.runtime.features[lower].name;
}

}  // namespace
}  // namespace fd
