// Mesh checks and the boundary-loop report.
#include <facedrive/mesh/mesh_check.h>

#include <gtest/gtest.h>

#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/toolkit/procedural_mesh.h>

namespace fd {
namespace {

std::string checkText(const std::string& obj) {
    auto parsed = parseObj(obj, "m.obj");
    EXPECT_TRUE(parsed.ok());
    auto result = checkMesh(parsed->mesh, &parsed->source);
    return result.ok() ? "" : result.error().message;
}

TEST(MeshCheck, AcceptsProceduralMeshes) {
    EXPECT_TRUE(checkMesh(toolkit::makeGrid(5, 4, 1, 1)).ok());
    EXPECT_TRUE(checkMesh(toolkit::makeAnnulus(0.5, 1, 4, 16)).ok());
    EXPECT_TRUE(checkMesh(toolkit::makeIcosphere(1, 2)).ok());
    EXPECT_TRUE(checkMesh(toolkit::makeCylinder(1, 1, 12, 4)).ok());
    EXPECT_TRUE(checkMesh(toolkit::makeSlitGrid(10, 10, 1, 1, 4)).ok());
}

TEST(MeshCheck, NamesTheOffendingLine) {
    const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    EXPECT_NE(checkText(quad + "f 1 2 3\nf 1 3 4\nf 3 2 1\n").find("m.obj:7: face (triangle 2): duplicate of m.obj:5"), std::string::npos);
    EXPECT_NE(checkText(quad + "f 1 2 2\nf 1 3 4\n").find("m.obj:5: face (triangle 0): degenerate triangle: repeated vertex"), std::string::npos);
    EXPECT_NE(checkText("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n").find("m.obj:4: face (triangle 0): degenerate triangle: zero area"), std::string::npos);
    EXPECT_NE(checkText(quad + "v 5 5 5\nf 1 2 3\nf 1 3 4\n").find("m.obj:5: vertex 4: isolated vertex"), std::string::npos);
    EXPECT_NE(checkText(quad + "v 0 0 1\nv 0 0 -1\nf 1 2 3\nf 2 1 5\nf 1 2 6\n").find("non-manifold edge 0-1"), std::string::npos);
}

TEST(MeshCheck, ReportsBoundaryLoops) {
    const MeshReport grid = describeMesh(toolkit::makeGrid(4, 3, 4.0, 3.0));
    ASSERT_EQ(grid.boundaryLoops.size(), 1u);
    EXPECT_DOUBLE_EQ(grid.boundaryLoops[0].length, 14.0);
    EXPECT_EQ(grid.eulerCharacteristic, 1);

    const MeshReport annulus = describeMesh(toolkit::makeAnnulus(0.5, 2.0, 4, 32));
    ASSERT_EQ(annulus.boundaryLoops.size(), 2u);
    EXPECT_EQ(annulus.boundaryLoops[0].vertices.size(), 32u);
    EXPECT_EQ(annulus.eulerCharacteristic, 0);

    const MeshReport slit = describeMesh(toolkit::makeSlitGrid(10, 10, 1, 1, 4));
    EXPECT_EQ(slit.boundaryLoops.size(), 2u);  // outer rim + mouth

    const MeshReport sphere = describeMesh(toolkit::makeIcosphere(1.0, 1));
    EXPECT_TRUE(sphere.boundaryLoops.empty());
    EXPECT_EQ(sphere.eulerCharacteristic, 2);
    EXPECT_EQ(sphere.components, 1);
}

}  // namespace
}  // namespace fd
