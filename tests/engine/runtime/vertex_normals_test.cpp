// Fan tables and vertex normals against the per-face formula.
#include <Eigen/Geometry>
#include <facedrive/runtime/vertex_normals.h>

#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <facedrive/toolkit/demo_face.h>
#include <facedrive/toolkit/procedural_mesh.h>

namespace fd {
namespace {

/// Reference: sum over incident faces of (b - a) x (c - a), normalised.
std::vector<float> faceNormals(const Mesh& mesh) {
    std::vector<Eigen::Vector3d> sum(static_cast<size_t>(mesh.vertexCount()), Eigen::Vector3d::Zero());
    for (int f = 0; f < mesh.triangleCount(); ++f) {
        const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)), b = mesh.vertices.row(mesh.triangles(f, 1)),
                              c = mesh.vertices.row(mesh.triangles(f, 2));
        for (int k = 0; k < 3; ++k) sum[mesh.triangles(f, k)] += (b - a).cross(c - a);
    }
    std::vector<float> out;
    for (const auto& n : sum)
        for (int c = 0; c < 3; ++c) out.push_back(static_cast<float>(n.normalized()[c]));
    return out;
}

void expectFanNormalsMatch(const Mesh& mesh) {
    const VertexFanTable fans = buildVertexFanTable(mesh.triangles, mesh.vertexCount());
    // Every triangle appears exactly once in each of its three corners' fans.
    int fanTriangles = 0;
    for (int v = 0; v < mesh.vertexCount(); ++v)
        for (int k = fans.offsets[v] + 1; k < fans.offsets[v + 1]; ++k) fanTriangles += fans.ring[k] >= 0 && fans.ring[k - 1] >= 0;
    EXPECT_EQ(fanTriangles, 3 * mesh.triangleCount());
    std::vector<float> positions;
    for (int v = 0; v < mesh.vertexCount(); ++v)
        for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(mesh.vertices(v, c)));
    std::vector<float> normals(positions.size());
    computeVertexNormals(positions.data(), fans, mesh.vertexCount(), normals.data());
    const std::vector<float> reference = faceNormals(mesh);
    for (size_t i = 0; i < normals.size(); ++i) ASSERT_NEAR(normals[i], reference[i], 1e-5) << "vertex " << i / 3;
}

TEST(VertexNormals, FansMatchTheFaceFormulaOnClosedOpenAndHoledMeshes) {
    expectFanNormalsMatch(toolkit::makeIcosphere(1.0, 2));
    expectFanNormalsMatch(toolkit::makeGrid(7, 5, 1.0, 1.0));
    expectFanNormalsMatch(toolkit::makeSlitGrid(12, 12, 1.0, 1.0, 6));
    expectFanNormalsMatch(toolkit::makeDemoFace(30).mesh);
}

TEST(VertexNormals, PinchedVertexGetsTwoFans) {
    // Two triangles sharing only vertex 0 (a bow tie).
    Mesh mesh;
    mesh.vertices.resize(5, 3);
    mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
    mesh.triangles.resize(2, 3);
    mesh.triangles << 0, 1, 2, 0, 3, 4;
    const VertexFanTable fans = buildVertexFanTable(mesh.triangles, mesh.vertexCount());
    EXPECT_EQ(fans.offsets[1] - fans.offsets[0], 5);  // r, r, -1, r, r
    EXPECT_EQ(std::count(fans.ring.begin(), fans.ring.begin() + fans.offsets[1], -1), 1);
    expectFanNormalsMatch(mesh);
}

TEST(VertexNormals, ReadNothingOutsideThePositions) {
    // The kernel loads 16 bytes per neighbour (the 4 bytes before its x, then x, y, z):
    // with NaN on either side of the array, a load that strays shows as a NaN normal. The
    // grid's first and last vertices are corners, neighbours of the vertices it reads most.
    const Mesh mesh = toolkit::makeGrid(3, 3, 1.0, 1.0);
    const int nv = mesh.vertexCount();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> guarded(3 * static_cast<size_t>(nv) + 8, nan);
    float* positions = guarded.data() + 4;
    for (int v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c) positions[3 * v + c] = static_cast<float>(mesh.vertices(v, c)) + (c == 2 ? 0.1f * static_cast<float>(v % 3) : 0.f);
    Mesh bent = mesh;
    for (int v = 0; v < nv; ++v) bent.vertices(v, 2) = positions[3 * v + 2];
    std::vector<float> normals(3 * static_cast<size_t>(nv));
    computeVertexNormals(positions, buildVertexFanTable(mesh.triangles, nv), nv, normals.data());
    const std::vector<float> reference = faceNormals(bent);
    for (size_t i = 0; i < normals.size(); ++i) ASSERT_NEAR(normals[i], reference[i], 1e-5) << "vertex " << i / 3;
}

}  // namespace
}  // namespace fd
