// A basis in the rig: the evaluators' blend against the dense sum, the face through every
// marker with the residual, seams welded, and bad bases refused with their source, shape
// and problem.
#include <facedrive/precompute/blendshape_rig.h>

#include <gtest/gtest.h>

#include <cmath>

#include <facedrive/core/missing_samples.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/toolkit/demo_face.h>
#include "support/lab_capture.h"
#include "support/test_rigs.h"

namespace fd {
namespace {

struct BasisRig {
    toolkit::DemoFace face = toolkit::makeDemoFace(30);
    BlendshapeSet basis = test::smoothBasis(face.mesh, 6);
    Rig rig = test::buildRig(face.mesh, face.features, {}, &basis);
};
const BasisRig& basisRig() {
    static const BasisRig r;
    return r;
}

/// rest + sum_k w_k delta_k, in double.
Eigen::MatrixX3d denseBlend(const BlendshapeSet& basis, const Mesh& mesh, const std::vector<float>& w) {
    Eigen::MatrixX3d p = mesh.vertices;
    for (size_t k = 0; k < basis.deltas.size(); ++k) p += w[k] * basis.deltas[k];
    return p;
}

TEST(BlendshapeRig, TheCpuBlendIsTheDenseSumAndSkipsNothingItNeeds) {
    const BasisRig& r = basisRig();
    const RigRuntime& rt = r.rig.runtime;
    ASSERT_TRUE(rt.supports(DeformationMethod::BlendshapesOnly));
    FrameParams frame = *prepareFrame(rt, rt.featureRest, DeformationMethod::BlendshapesOnly, 0.5);
    frame.weights = {0.0f, 0.8f, 0.25f, 0.0f, 1.0f, 0.5f};  // zeros: entries the evaluator skips
    std::vector<float> positions(3 * static_cast<size_t>(rt.mesh.vertexCount()));
    evaluateOnCpu(rt.tables, frame, positions.data());
    const Eigen::MatrixX3d expected = denseBlend(r.basis, rt.mesh, frame.weights);
    double worst = 0;
    for (int v = 0; v < rt.mesh.vertexCount(); ++v)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(positions[3 * v + c] - expected(v, c)));
    EXPECT_LT(worst, 1e-5 * boundingBoxDiagonal(rt.mesh.vertices));
    EXPECT_GT(r.rig.blendshapes->fill, 0.0);
    EXPECT_LE(r.rig.blendshapes->fill, 1.0);
}

TEST(BlendshapeRig, WithTheResidualTheFaceMeetsEveryMarker) {
    const RigRuntime& rt = basisRig().rig.runtime;
    std::srand(4);
    Eigen::MatrixX3d targets = rt.featureRest + 0.05 * Eigen::MatrixX3d::Random(rt.featureCount(), 3);
    targets.row(7).setConstant(kMissing);  // a missing one is completed, not met
    auto frame = prepareFrame(rt, targets, DeformationMethod::Blendshapes, 0.5);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    std::vector<float> positions(3 * static_cast<size_t>(rt.mesh.vertexCount()));
    evaluateOnCpu(rt.tables, *frame, positions.data());
    for (int i = 0; i < rt.featureCount(); ++i) {
        if (i == 7) continue;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(positions[3 * rt.features[i].vertex + c], targets(i, c), 1e-5) << rt.features[i].name;
    }
}

TEST(BlendshapeRig, SeamCopiesMoveTogetherAndDisagreementsAreReported) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(24);
    std::vector<int> copyOf;
    const Mesh cut = test::cutAlongSeam(face.mesh, copyOf);
    BlendshapeSet basis = test::smoothBasis(cut, 2);
    const int nv = face.mesh.vertexCount();
    basis.deltas[0].row(nv) += Eigen::RowVector3d(0.01, 0.0, 0.0);  // one copy moved apart from its twin
    const Rig rig = test::buildRig(cut, face.features, {}, &basis);
    ASSERT_TRUE(rig.blendshapes.has_value());
    EXPECT_EQ(rig.blendshapes->seamPoints, 1);
    FrameParams frame = *prepareFrame(rig.runtime, rig.runtime.featureRest, DeformationMethod::BlendshapesOnly, 0.5);
    frame.weights = {1.0f, 1.0f};
    std::vector<float> p(3 * static_cast<size_t>(cut.vertexCount()));
    evaluateOnCpu(rig.runtime.tables, frame, p.data());
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p[3 * nv + c], p[3 * copyOf[0] + c]);
}

TEST(BlendshapeRig, BadBasesAreRefusedWithTheSourceTheShapeAndTheProblem) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(20);
    const BlendshapeSet good = test::smoothBasis(face.mesh, 2);
    const auto refused = [&](BlendshapeSet set, const std::string& expected) {
        set.source = "shapes/";
        auto rig = Rig::build(face.mesh, face.features, {}, &set);
        ASSERT_FALSE(rig.ok()) << expected;
        EXPECT_NE(rig.error().message.find("shapes/: "), std::string::npos) << rig.error().message;
        EXPECT_NE(rig.error().message.find(expected), std::string::npos) << rig.error().message;
    };
    BlendshapeSet shorter = good;
    shorter.deltas[1].conservativeResize(face.mesh.vertexCount() - 1, 3);
    refused(shorter, "shape 'shape0_R' has " + std::to_string(face.mesh.vertexCount() - 1) + " vertices");
    BlendshapeSet infinite = good;
    infinite.deltas[0](5, 1) = INFINITY;
    refused(infinite, "shape 'shape0_L' moves vertex 5 by a value that is not finite");
    BlendshapeSet twice = good;
    twice.names[1] = twice.names[0];
    refused(twice, "two shapes are named 'shape0_L'");
    refused(BlendshapeSet{}, "no shapes");
    // A shape that moves no feature is kept, and reported.
    BlendshapeSet silent = good;
    silent.deltas[1].setZero();
    const Rig rig = test::buildRig(face.mesh, face.features, {}, &silent);
    ASSERT_TRUE(rig.blendshapes.has_value());
    ASSERT_EQ(rig.blendshapes->silent.size(), 1u);
    EXPECT_EQ(rig.blendshapes->silent[0], "shape0_R");
}

}  // namespace
}  // namespace fd
