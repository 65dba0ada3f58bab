#include <facedrive/runtime/rbf_kernels.h>

#include <limits>

namespace fd {

Eigen::VectorXd nearestNeighborRadii(const Eigen::MatrixXd& distances) {
    const Eigen::Index n = distances.rows();
    Eigen::VectorXd radii(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        double best = std::numeric_limits<double>::infinity();
        for (Eigen::Index i = 0; i < n; ++i)
            if (i != j) best = std::min(best, distances(i, j));
        radii[j] = best;
    }
    return radii;
}

Eigen::MatrixXd pairwiseDistances(const Eigen::MatrixX3d& points) {
    const Eigen::Index n = points.rows();
    Eigen::MatrixXd d(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) d(i, j) = (points.row(i) - points.row(j)).norm();
    return d;
}

}  // namespace fd
