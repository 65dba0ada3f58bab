// The precompute of a dense face on a simplified copy (RigOptions::coarseVertices), against
// the same precompute at full resolution: the independent reference.
#include <facedrive/precompute/rig.h>

#include <gtest/gtest.h>

#include <facedrive/toolkit/demo_face.h>
#include <facedrive/toolkit/motion_difference.h>
#include "support/test_rigs.h"

namespace fd {
namespace {

/// The face's performance at a few moments, as feature targets.
std::vector<Eigen::MatrixX3d> performance(const toolkit::DemoFace& face, const RigRuntime& rig) {
    std::vector<Eigen::MatrixX3d> targets;
    for (double t : {0.2, 0.45, 0.7}) targets.push_back(rig.featureRest + toolkit::demoFeatureMotion(face, t));
    return targets;
}

double motionDifference(const toolkit::DemoFace& face, const RigRuntime& rig, const RigRuntime& reference, DeformationMethod method) {
    return toolkit::motionDifference(rig, reference, performance(face, reference), method);
}

TEST(Multilevel, ASimplifiedSolveMovesTheFaceAsTheFullOne) {
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(20000);
    RigOptions full, simplified;
    full.coarseVertices = 0;
    simplified.coarseVertices = 12000;
    simplified.buildGrbf = false;  // with GRBF the geodesics are solved at full resolution (below)
    const Rig reference = test::buildRig(face.mesh, face.features, full);
    const Rig rig = test::buildRig(face.mesh, face.features, simplified);
    EXPECT_EQ(reference.timings.solvedPoints, reference.surfacePoints.pointCount());
    EXPECT_EQ(rig.timings.solvedPoints, 12000);
    // docs/MULTILEVEL.md: within 0.005 of the full solve's motion (the fidelity figures'
    // tolerance; 0.0021 measured). PBW reads distances solved again at full resolution, so
    // PBW and the hybrid (PBW and a Euclidean RBF) move as the full solve's.
    EXPECT_LT(motionDifference(face, rig.runtime, reference.runtime, DeformationMethod::Biharmonic), 0.005);
    EXPECT_LT(motionDifference(face, rig.runtime, reference.runtime, DeformationMethod::Hybrid), 1e-6);
    EXPECT_LT(motionDifference(face, rig.runtime, reference.runtime, DeformationMethod::Pbw), 1e-6);
    // The features still follow their markers exactly.
    const std::vector<float>& weight = rig.runtime.tables.biharmonicWeight;
    for (int i = 0; i < rig.runtime.featureCount(); ++i) {
        const size_t slot = static_cast<size_t>(face.features[i].vertex) * kBiharmonicWeightsPerVertex;
        const auto largest = std::max_element(weight.begin() + slot, weight.begin() + slot + kBiharmonicWeightsPerVertex);
        EXPECT_EQ(*largest, 1.0f);
        EXPECT_EQ(rig.runtime.tables.biharmonicFeature[slot + (largest - (weight.begin() + slot))], i);
        EXPECT_EQ(rig.geodesics(face.features[i].vertex, i), 0.0);
    }
    // GRBF's kernel turns the copy's small errors of the distances into large ones of the
    // face: with it, the geodesics are solved at full resolution, the weights still on the copy.
    simplified.buildGrbf = true;
    const Rig withGrbf = test::buildRig(face.mesh, face.features, simplified);
    EXPECT_EQ(withGrbf.timings.solvedPoints, 12000);
    EXPECT_LT(motionDifference(face, withGrbf.runtime, reference.runtime, DeformationMethod::Grbf), 1e-6);
    EXPECT_LT(motionDifference(face, withGrbf.runtime, reference.runtime, DeformationMethod::Biharmonic), 0.005);
}

TEST(Multilevel, AFaceNoDenserThanTheCopyIsSolvedWhole) {
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(5000);
    RigOptions options;
    options.coarseVertices = 5000 + 1000;
    const Rig rig = test::buildRig(face.mesh, face.features, options);
    EXPECT_EQ(rig.timings.solvedPoints, rig.surfacePoints.pointCount());
}

TEST(Multilevel, ProgressGoesForwardStageByStageToTheEnd) {
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(5000);
    RigOptions options;
    options.coarseVertices = 2000;
    std::vector<PrecomputeProgress> told;
    options.progress = [&told](const PrecomputeProgress& p) { told.push_back(p); };
    const Rig rig = test::buildRig(face.mesh, face.features, options);
    ASSERT_GE(told.size(), 6u);
    EXPECT_STREQ(told.front().stage, "simplifying");
    EXPECT_EQ(told.front().fraction, 0.0);
    EXPECT_STREQ(told.back().stage, "done");
    EXPECT_EQ(told.back().fraction, 1.0);
    for (size_t k = 1; k < told.size(); ++k) EXPECT_GE(told[k].fraction, told[k - 1].fraction) << told[k].stage;
    EXPECT_EQ(told.front().points, rig.surfacePoints.pointCount());
    EXPECT_EQ(told.front().solvedPoints, 2000);
    EXPECT_EQ(told.front().expectedBytes, estimatePrecomputeBytes(rig.surfacePoints.pointCount(), rig.runtime.featureCount(), options));
}

}  // namespace
}  // namespace fd
