#include "support/analytic_distances.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <facedrive/mesh/mesh_topology.h>

namespace fd::test {

ErrorStats measureAgainst(const Mesh& mesh, const std::vector<int>& sources, const Eigen::MatrixXd& d, const Analytic& exact) {
    const double h = meanEdgeLength(mesh);
    ErrorStats stats;
    int count = 0;
    for (size_t s = 0; s < sources.size(); ++s) {
        const Eigen::Vector3d src = mesh.vertices.row(sources[s]);
        EXPECT_DOUBLE_EQ(d(sources[s], static_cast<int>(s)), 0.0);
        for (int v = 0; v < mesh.vertexCount(); ++v) {
            const double truth = exact(src, mesh.vertices.row(v));
            if (truth <= 2.0 * h) continue;
            const double rel = std::abs(d(v, static_cast<int>(s)) - truth) / truth;
            stats.meanRelative += rel;
            stats.maxRelative = std::max(stats.maxRelative, rel);
            ++count;
        }
    }
    stats.meanRelative /= count;
    return stats;
}

double planeDistance(const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return (p - s).norm(); }

double aroundHoleDistance(double r, const Eigen::Vector3d& s3, const Eigen::Vector3d& p3) {
    const Eigen::Vector2d s = s3.head<2>(), p = p3.head<2>();
    const Eigen::Vector2d dir = p - s;
    if (dir.norm() < 1e-12) return 0.0;
    const double t = std::clamp(-s.dot(dir) / dir.squaredNorm(), 0.0, 1.0);
    if ((s + t * dir).norm() >= r - 1e-9) return dir.norm();  // the straight segment misses the hole
    const double ls = std::max(r, s.norm()), lp = std::max(r, p.norm());
    const double angle = std::acos(std::clamp(s.dot(p) / (ls * lp), -1.0, 1.0));
    const double arc = angle - std::acos(r / ls) - std::acos(r / lp);
    return std::sqrt(ls * ls - r * r) + std::sqrt(lp * lp - r * r) + r * arc;
}

double sphereDistance(double R, const Eigen::Vector3d& s, const Eigen::Vector3d& p) { return R * std::acos(std::clamp(s.dot(p) / (R * R), -1.0, 1.0)); }

double cylinderDistance(double R, const Eigen::Vector3d& s, const Eigen::Vector3d& p) {
    double dtheta = std::abs(std::atan2(p.y(), p.x()) - std::atan2(s.y(), s.x()));
    dtheta = std::min(dtheta, 2.0 * std::numbers::pi - dtheta);
    return std::hypot(R * dtheta, p.z() - s.z());
}

}  // namespace fd::test
