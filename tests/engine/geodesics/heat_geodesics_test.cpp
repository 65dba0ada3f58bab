// Heat-method geodesics against analytic distances on procedural surfaces.
#include <facedrive/geodesics/heat_geodesics.h>

#include <gtest/gtest.h>

#include <cmath>

#include <facedrive/mesh/mesh_check.h>
#include <facedrive/toolkit/procedural_mesh.h>
#include "support/analytic_distances.h"
#include "support/test_rigs.h"

namespace fd {
namespace {

using test::Analytic;
using test::aroundHoleDistance;
using test::planeDistance;

test::ErrorStats measure(const Mesh& mesh, const std::vector<int>& sources, const Analytic& exact, const HeatGeodesicOptions& options = {}) {
    EXPECT_TRUE(checkMesh(mesh).ok());
    auto solver = HeatGeodesicSolver::create(mesh, options);
    EXPECT_TRUE(solver.ok());
    return test::measureAgainst(mesh, sources, solver->distances(sources), exact);
}

using test::nearestVertex;
TEST(HeatGeodesics, PlaneConvergesToEuclidean) {
    const Mesh coarse = toolkit::makeGrid(20, 20, 2.0, 2.0), fine = toolkit::makeGrid(60, 60, 2.0, 2.0);
    const auto e1 = measure(coarse, {nearestVertex(coarse, {0, 0, 0}), 0}, planeDistance);
    const auto e2 = measure(fine, {nearestVertex(fine, {0, 0, 0}), 0}, planeDistance);
    EXPECT_LT(e1.meanRelative, 0.02);   // measured 1.45%
    EXPECT_LT(e2.meanRelative, 0.012);  // measured 0.85%
    EXPECT_LT(e2.meanRelative, e1.meanRelative);
}

TEST(HeatGeodesics, PathsWrapAroundCircularHole) {
    const double r = 0.5;
    const Analytic exact = [r](const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return aroundHoleDistance(r, s, p); };
    const Mesh coarse = toolkit::makeAnnulus(r, 2.0, 16, 64), fine = toolkit::makeAnnulus(r, 2.0, 40, 160);
    const auto e1 = measure(coarse, {nearestVertex(coarse, {1.2, 0, 0})}, exact);
    const auto e2 = measure(fine, {nearestVertex(fine, {1.2, 0, 0})}, exact);
    // Paths hugging the hole are where the heat method is least accurate.
    EXPECT_LT(e1.meanRelative, 0.045);  // measured 3.5%
    EXPECT_LT(e2.meanRelative, 0.03);   // measured 2.2%
    EXPECT_LT(e2.meanRelative, e1.meanRelative);

    // The point opposite the source is reached around the hole, not through it.
    auto solver = HeatGeodesicSolver::create(fine);
    ASSERT_TRUE(solver.ok());
    const int source = nearestVertex(fine, {1.2, 0, 0}), opposite = nearestVertex(fine, {-1.2, 0, 0});
    const double d = solver->distances({source})(opposite, 0);
    const double truth = exact(fine.vertices.row(source), fine.vertices.row(opposite));
    EXPECT_GT(d, 2.4 * 1.1);
    EXPECT_NEAR(d, truth, 0.05 * truth);  // measured 3.6%
}

TEST(HeatGeodesics, SphereGreatCircleDistance) {
    const double R = 1.5;
    const Analytic exact = [R](const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return test::sphereDistance(R, s, p); };
    const Mesh coarse = toolkit::makeIcosphere(R, 3), fine = toolkit::makeIcosphere(R, 5);
    const auto e1 = measure(coarse, {0, 17}, exact);
    const auto e2 = measure(fine, {0, 17}, exact);
    EXPECT_LT(e1.meanRelative, 0.02);  // measured 1.6%
    EXPECT_LT(e2.meanRelative, 0.01);  // measured 0.7%
    EXPECT_LT(e2.meanRelative, e1.meanRelative);
}

TEST(HeatGeodesics, CylinderUnrolledDistance) {
    const double R = 1.0;
    const Analytic exact = [R](const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return test::cylinderDistance(R, s, p); };
    const Mesh coarse = toolkit::makeCylinder(R, 4.0, 32, 20), fine = toolkit::makeCylinder(R, 4.0, 96, 60);
    const auto e1 = measure(coarse, {nearestVertex(coarse, {R, 0, 2.0})}, exact);
    const auto e2 = measure(fine, {nearestVertex(fine, {R, 0, 2.0})}, exact);
    EXPECT_LT(e1.meanRelative, 0.02);   // measured 1.5%
    EXPECT_LT(e2.meanRelative, 0.012);  // measured 0.9%
    EXPECT_LT(e2.meanRelative, e1.meanRelative);
}

TEST(HeatGeodesics, LipsAcrossASlitAreFarApart) {
    // 40 x 40 quads over 2 x 2: the slit is 0.05 tall and 1.0 long.
    const Mesh mesh = toolkit::makeSlitGrid(40, 40, 2.0, 2.0, 20);
    const int upper = nearestVertex(mesh, {0, 0.05 / 2 + 0.0125, 0}), lower = nearestVertex(mesh, {0, -0.0125, 0});
    ASSERT_NEAR((mesh.vertices.row(upper) - mesh.vertices.row(lower)).norm(), 0.05, 1e-12);
    auto solver = HeatGeodesicSolver::create(mesh);
    ASSERT_TRUE(solver.ok());
    // Around either end of the slit: at least 2 * half its length.
    EXPECT_GT(solver->distances({upper})(lower, 0), 0.95);
}

TEST(HeatGeodesics, BoundaryConditionsAgreeAwayFromTheBoundary) {
    const Mesh mesh = toolkit::makeGrid(40, 40, 2.0, 2.0);
    const int center = nearestVertex(mesh, {0, 0, 0}), probe = nearestVertex(mesh, {0.5, 0.3, 0});
    const double truth = (mesh.vertices.row(probe) - mesh.vertices.row(center)).norm();
    for (HeatBoundary b : {HeatBoundary::Neumann, HeatBoundary::Dirichlet, HeatBoundary::Average}) {
        auto solver = HeatGeodesicSolver::create(mesh, {1.0, b});
        ASSERT_TRUE(solver.ok());
        EXPECT_NEAR(solver->distances({center})(probe, 0), truth, 0.03 * truth) << static_cast<int>(b);
    }
}

TEST(HeatGeodesics, OtherComponentIsInfinitelyFar) {
    Mesh a = toolkit::makeGrid(4, 4, 1.0, 1.0);
    Mesh two;
    two.vertices.resize(2 * a.vertexCount(), 3);
    two.vertices << a.vertices, (a.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0));
    two.triangles.resize(2 * a.triangleCount(), 3);
    two.triangles << a.triangles, (a.triangles.array() + a.vertexCount()).matrix();
    auto solver = HeatGeodesicSolver::create(two);
    ASSERT_TRUE(solver.ok());
    const Eigen::MatrixXd d = solver->distances({0});
    EXPECT_TRUE(std::isinf(d(a.vertexCount(), 0)));
    EXPECT_TRUE(std::isfinite(d(a.vertexCount() - 1, 0)));
}

}  // namespace
}  // namespace fd
