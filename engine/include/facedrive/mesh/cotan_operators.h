#pragma once
/// \file cotan_operators.h
/// Discrete differential operators on triangle meshes (cotangent formulas), as used
/// by the heat method (Crane, Weischedel, Wardetzky 2013, section 3.2).

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <facedrive/runtime/mesh.h>

namespace fd {

/// #V x #V positive semi-definite cotangent Laplacian:
/// L_ij = -(cot a_ij + cot b_ij) / 2 for each edge ij, L_ii = -sum_j L_ij.
Eigen::SparseMatrix<double> cotanLaplacian(const Mesh& mesh);

/// #V lumped (barycentric) vertex areas: a third of each incident triangle.
Eigen::VectorXd lumpedMass(const Mesh& mesh);

/// Per-triangle geometry reused for every gradient/divergence evaluation.
struct TriangleGeometry {
    /// #F x 9: for each corner c, the vector N x e_c / (2 A), e_c the edge opposite c.
    Eigen::MatrixXd gradientBasis;
    /// #F x 3: cotangent of the angle at each corner.
    Eigen::MatrixX3d cotangents;
};

/// Precomputes TriangleGeometry (the mesh must have no degenerate triangle).
TriangleGeometry triangleGeometry(const Mesh& mesh);

/// #V integrated divergence of the unit field -grad(u)/|grad(u)| (the heat method's
/// steps II and III fused). Faces where grad(u) vanishes contribute nothing.
Eigen::VectorXd divergenceOfNormalizedGradient(const Mesh& mesh, const TriangleGeometry& geometry, const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace fd
