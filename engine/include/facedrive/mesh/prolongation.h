#pragma once
/// \file prolongation.h
/// Values solved on a simplified mesh (facedrive/mesh/mesh_simplification.h), carried to
/// the fine mesh it was made from: each fine vertex reads the closest point of the coarse
/// surface, barycentric in one coarse triangle. The triangle is sought only around the
/// coarse vertices nearest along the fine surface, so a lip never reads the other lip
/// across a closed mouth, however close they are in space.
#include <array>
#include <vector>

#include <Eigen/Core>

#include <facedrive/mesh/mesh_simplification.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

class Prolongation {
public:
    /// `coarse` must have been simplified from `fine`.
    Prolongation(const Mesh& fine, const SimplifiedMesh& coarse);

    int fineCount() const { return static_cast<int>(m_corner.size()); }
    /// The coarse vertices fine vertex `v` reads, and their barycentric weights (sum 1).
    /// A coarse vertex reads itself alone.
    const std::array<int, 3>& corners(int v) const { return m_corner[v]; }
    const std::array<double, 3>& weights(int v) const { return m_weight[v]; }

    /// #fine x k values from #coarse x k.
    Eigen::MatrixXd apply(const Eigen::MatrixXd& coarseValues) const;

private:
    std::vector<std::array<int, 3>> m_corner;
    std::vector<std::array<double, 3>> m_weight;
};

}  // namespace fd
