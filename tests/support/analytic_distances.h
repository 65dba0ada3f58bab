#pragma once
// Analytic geodesic distances on procedural surfaces, and error statistics against them.
#include <functional>
#include <vector>
#include <Eigen/Core>

#include <facedrive/runtime/mesh.h>

namespace fd::test {

struct ErrorStats {
    double meanRelative = 0.0;  // over vertices farther than two mean edge lengths
    double maxRelative = 0.0;
};

using Analytic = std::function<double(const Eigen::Vector3d& source, const Eigen::Vector3d& p)>;

/// Relative errors of computed distances (#V x sources) against an analytic answer.
ErrorStats measureAgainst(const Mesh& mesh, const std::vector<int>& sources, const Eigen::MatrixXd& computed, const Analytic& exact);

double planeDistance(const Eigen::Vector3d& s, const Eigen::Vector3d& p);
/// Shortest path in the plane z = 0 around a disc of radius r at the origin.
double aroundHoleDistance(double r, const Eigen::Vector3d& s, const Eigen::Vector3d& p);
/// Great-circle distance on a sphere of radius R at the origin.
double sphereDistance(double R, const Eigen::Vector3d& s, const Eigen::Vector3d& p);
/// Unrolled distance on a cylinder of radius R around the z axis.
double cylinderDistance(double R, const Eigen::Vector3d& s, const Eigen::Vector3d& p);

}  // namespace fd::test
