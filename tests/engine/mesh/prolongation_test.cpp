// Carrying values from a simplified mesh to its fine one (facedrive/mesh/prolongation.h).
#include <facedrive/mesh/prolongation.h>

#include <gtest/gtest.h>

#include <facedrive/toolkit/demo_face.h>
#include <facedrive/toolkit/procedural_mesh.h>
#include "support/test_rigs.h"

namespace fd {
namespace {

SimplifiedMesh simplified(const Mesh& mesh, int target) {
    auto coarse = simplifyMesh(mesh, target, {});
    EXPECT_TRUE(coarse.ok());
    return std::move(coarse).value();
}

TEST(Prolongation, ReadsALinearFunctionExactlyOnAPlane) {
    const Mesh fine = toolkit::makeGrid(60, 60, 2.0, 2.0);
    const SimplifiedMesh coarse = simplified(fine, 600);
    const Prolongation prolong(fine, coarse);
    const auto f = [](const Eigen::RowVector3d& p) { return 2 * p.x() - 3 * p.y() + 1; };
    Eigen::MatrixXd values(coarse.mesh.vertexCount(), 1);
    for (int c = 0; c < coarse.mesh.vertexCount(); ++c) values(c, 0) = f(coarse.mesh.vertices.row(c));
    const Eigen::MatrixXd read = prolong.apply(values);
    for (int v = 0; v < fine.vertexCount(); ++v) ASSERT_NEAR(read(v, 0), f(fine.vertices.row(v)), 1e-12) << "vertex " << v;
}

TEST(Prolongation, ACoarseVertexReadsItselfAndEveryWeightIsConvex) {
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(5000);
    const SimplifiedMesh coarse = simplified(face.mesh, 1500);
    const Prolongation prolong(face.mesh, coarse);
    for (int v = 0; v < face.mesh.vertexCount(); ++v) {
        const auto& w = prolong.weights(v);
        ASSERT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
        for (double x : w) ASSERT_GE(x, 0.0);
        if (coarse.coarseVertex[v] >= 0) {
            EXPECT_EQ(prolong.corners(v)[0], coarse.coarseVertex[v]);
            EXPECT_EQ(w[0], 1.0);
        }
    }
}

TEST(Prolongation, ALipReadsOnlyItsOwnLip) {
    // The slit is one quad (0.05) wide; the coarse mesh's edges are twice that, so the
    // nearest coarse triangle in space is often across the mouth.
    const test::MouthPatch patch = test::makeMouthPatch();
    const SimplifiedMesh coarse = simplified(patch.mesh, patch.mesh.vertexCount() / 4);
    const Prolongation prolong(patch.mesh, coarse);
    int lipVertices = 0;
    for (int v = 0; v < patch.mesh.vertexCount(); ++v) {
        const Eigen::RowVector3d p = patch.mesh.vertices.row(v);
        if (std::abs(p.x()) > 0.4 || std::abs(p.y() - 0.025) > 0.2) continue;  // near the slit, away from its ends
        ++lipVertices;
        const bool upper = p.y() > 0.025;
        for (int k = 0; k < 3; ++k) {
            if (prolong.weights(v)[k] == 0) continue;
            const double y = coarse.mesh.vertices(prolong.corners(v)[k], 1);
            ASSERT_EQ(y > 0.025, upper) << "vertex " << v << " at y = " << p.y() << " reads a coarse vertex at y = " << y;
        }
    }
    EXPECT_GT(lipVertices, 100);
}

}  // namespace
}  // namespace fd
