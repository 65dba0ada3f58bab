// Front propagation with exact unfolding against analytic distances.
#include <facedrive/geodesics/marching_geodesics.h>

#include <gtest/gtest.h>

#include <cstdio>

#include <facedrive/geodesics/geodesics.h>
#include <facedrive/toolkit/procedural_mesh.h>
#include "support/analytic_distances.h"
#include "support/test_rigs.h"

namespace fd {
namespace {

using test::nearestVertex;

test::ErrorStats measure(const Mesh& mesh, const std::vector<int>& sources, const test::Analytic& exact) {
    const test::ErrorStats e = test::measureAgainst(mesh, sources, MarchingGeodesicSolver(mesh).distances(sources), exact);
    std::printf("  %d vertices: mean %.4f%%, max %.4f%%\n", mesh.vertexCount(), 100 * e.meanRelative, 100 * e.maxRelative);
    return e;
}

TEST(MarchingGeodesics, ExactOnAPlane) {
    // Every unfolded straight line is found: exact up to rounding, at any resolution.
    const Mesh mesh = toolkit::makeGrid(30, 30, 2.0, 2.0);
    const auto e = measure(mesh, {nearestVertex(mesh, {0.1, -0.2, 0}), 0}, test::planeDistance);
    EXPECT_LT(e.maxRelative, 1e-9);
}

TEST(MarchingGeodesics, PathsWrapAroundCircularHole) {
    const double r = 0.5;
    const test::Analytic exact = [r](const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return test::aroundHoleDistance(r, s, p); };
    // The mesh approximates the hole by a polygon, so the error shrinks with refinement.
    const Mesh coarse = toolkit::makeAnnulus(r, 2.0, 16, 64), fine = toolkit::makeAnnulus(r, 2.0, 40, 160);
    const auto e1 = measure(coarse, {nearestVertex(coarse, {1.2, 0, 0})}, exact);
    const auto e2 = measure(fine, {nearestVertex(fine, {1.2, 0, 0})}, exact);
    EXPECT_LT(e1.meanRelative, 0.004);  // measured 0.17%
    EXPECT_LT(e2.meanRelative, 0.002);  // measured 0.06%
    EXPECT_LT(e2.meanRelative, e1.meanRelative);
}

TEST(MarchingGeodesics, SphereGreatCircleDistance) {
    const double R = 1.5;
    const test::Analytic exact = [R](const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return test::sphereDistance(R, s, p); };
    const Mesh coarse = toolkit::makeIcosphere(R, 3), fine = toolkit::makeIcosphere(R, 5);
    const auto e1 = measure(coarse, {0, 17}, exact);
    const auto e2 = measure(fine, {0, 17}, exact);
    EXPECT_LT(e1.meanRelative, 0.01);
    EXPECT_LT(e2.meanRelative, 0.003);
    EXPECT_LT(e2.meanRelative, e1.meanRelative);
}

TEST(MarchingGeodesics, CylinderUnrolledDistance) {
    const double R = 1.0;
    const test::Analytic exact = [R](const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return test::cylinderDistance(R, s, p); };
    const Mesh coarse = toolkit::makeCylinder(R, 4.0, 32, 20), fine = toolkit::makeCylinder(R, 4.0, 96, 60);
    const auto e1 = measure(coarse, {nearestVertex(coarse, {R, 0, 2.0})}, exact);
    const auto e2 = measure(fine, {nearestVertex(fine, {R, 0, 2.0})}, exact);
    EXPECT_LT(e1.meanRelative, 0.01);
    EXPECT_LT(e2.meanRelative, 0.003);
    EXPECT_LT(e2.meanRelative, e1.meanRelative);
}

TEST(MarchingGeodesics, LipsAcrossASlitAreFarApart) {
    const Mesh mesh = toolkit::makeSlitGrid(40, 40, 2.0, 2.0, 20);  // slit 0.05 tall, x in [-0.5, 0.5]
    const int upper = nearestVertex(mesh, {0, 0.05, 0}), lower = nearestVertex(mesh, {0, 0, 0});
    const double d = MarchingGeodesicSolver(mesh).distances({upper})(lower, 0);
    // Exactly: along the rectangular hole's rim around one end, 0.5 + 0.05 + 0.5.
    EXPECT_NEAR(d, 1.05, 1e-9);
}

TEST(MarchingGeodesics, OtherComponentIsInfinitelyFar) {
    const Mesh a = toolkit::makeGrid(4, 4, 1.0, 1.0);
    Mesh two;
    two.vertices.resize(2 * a.vertexCount(), 3);
    two.vertices << a.vertices, (a.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0));
    two.triangles.resize(2 * a.triangleCount(), 3);
    two.triangles << a.triangles, (a.triangles.array() + a.vertexCount()).matrix();
    const Eigen::MatrixXd d = MarchingGeodesicSolver(two).distances({0});
    EXPECT_TRUE(std::isinf(d(a.vertexCount(), 0)));
    EXPECT_NEAR(d(a.vertexCount() - 1, 0), std::sqrt(2.0), 1e-12);
}

TEST(MarchingGeodesics, WithinARadiusTheDistancesAreTheWholeFrontsAndTheRestIsLeftAlone) {
    const Mesh mesh = test::makeCurvedPatch(40);
    const MarchingGeodesicSolver solver(mesh);
    const int source = mesh.vertexCount() / 2 + 7;
    std::vector<double> whole(static_cast<size_t>(mesh.vertexCount())), within(whole.size(), -1.0);
    solver.distancesFrom(source, whole.data());
    solver.distancesWithin(source, 0.5, within.data());
    int reached = 0;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        if (whole[v] <= 0.5) {
            ASSERT_EQ(within[v], whole[v]) << "vertex " << v;
            ++reached;
        } else ASSERT_EQ(within[v], -1.0) << "vertex " << v << " beyond the radius was written";
    }
    EXPECT_GT(reached, 50);
    EXPECT_LT(reached, mesh.vertexCount() / 2);
}

TEST(Geodesics, BothMethodsAgreeOnASmoothSurface) {
    const Mesh mesh = toolkit::makeIcosphere(1.0, 4);
    GeodesicOptions heat, marching;
    heat.method = GeodesicMethod::Heat;
    auto a = computeGeodesics(mesh, {0, 100}, heat), b = computeGeodesics(mesh, {0, 100}, marching);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_LT(((*a - *b).cwiseAbs()).maxCoeff(), 0.05);
}

}  // namespace
}  // namespace fd
