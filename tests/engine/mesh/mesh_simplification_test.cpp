// Simplification for the multilevel precompute (facedrive/mesh/mesh_simplification.h).
#include <facedrive/mesh/mesh_simplification.h>

#include <gtest/gtest.h>

#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/toolkit/demo_face.h>

namespace fd {
namespace {

std::vector<int> vertices(const std::vector<FeaturePoint>& features) {
    std::vector<int> v;
    for (const FeaturePoint& f : features) v.push_back(f.vertex);
    return v;
}

TEST(MeshSimplification, KeepsTheSurfaceItsHolesAndEveryKeptVertexWhereTheyWere) {
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(5000);  // mouth and eye holes, an open neck
    const std::vector<int> keep = vertices(face.features);
    auto coarse = simplifyMesh(face.mesh, 1500, keep);
    ASSERT_TRUE(coarse.ok()) << coarse.error().message;
    EXPECT_EQ(coarse->mesh.vertexCount(), 1500);
    ASSERT_TRUE(checkMesh(coarse->mesh).ok()) << checkMesh(coarse->mesh).error().message;
    const MeshReport fine = describeMesh(face.mesh), simplified = describeMesh(coarse->mesh);
    EXPECT_EQ(simplified.components, fine.components);
    EXPECT_EQ(simplified.eulerCharacteristic, fine.eulerCharacteristic);
    EXPECT_EQ(simplified.boundaryLoops.size(), fine.boundaryLoops.size());
    for (int c = 0; c < coarse->mesh.vertexCount(); ++c) {
        const int v = coarse->fineVertex[c];
        ASSERT_EQ(coarse->coarseVertex[v], c);
        ASSERT_EQ(coarse->mesh.vertices.row(c), face.mesh.vertices.row(v)) << "coarse vertex " << c << " moved";
    }
    for (int v : keep) EXPECT_GE(coarse->coarseVertex[v], 0) << "kept vertex " << v << " was collapsed";
}

TEST(MeshSimplification, SpacingStaysEvenWhereTheSurfaceIsFlat) {
    // A quadric simplifier leaves few vertices where the surface is flat (the demo face's
    // neck and the back of its head); a solve there would not resolve its screening length.
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(20000);
    auto coarse = simplifyMesh(face.mesh, 5000, vertices(face.features));
    ASSERT_TRUE(coarse.ok());
    const Mesh& m = coarse->mesh;
    double longest = 0;
    for (int t = 0; t < m.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) longest = std::max(longest, (m.vertices.row(m.triangles(t, k)) - m.vertices.row(m.triangles(t, (k + 1) % 3))).norm());
    EXPECT_LT(longest, 3.5 * meanEdgeLength(m));
}

TEST(MeshSimplification, StopsWhereNoCollapseKeepsTheSurface) {
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(5000);
    auto coarse = simplifyMesh(face.mesh, 10, {});
    ASSERT_TRUE(coarse.ok());
    EXPECT_GT(coarse->mesh.vertexCount(), 10);  // holes need their triangles round them
    EXPECT_TRUE(checkMesh(coarse->mesh).ok());
    EXPECT_EQ(describeMesh(coarse->mesh).boundaryLoops.size(), describeMesh(face.mesh).boundaryLoops.size());
}

TEST(MeshSimplification, RefusesAKeptVertexOutOfRange) {
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(5000);
    auto coarse = simplifyMesh(face.mesh, 1000, {face.mesh.vertexCount()});
    ASSERT_FALSE(coarse.ok());
    EXPECT_NE(coarse.error().message.find("out of range"), std::string::npos) << coarse.error().message;
}

}  // namespace
}  // namespace fd
