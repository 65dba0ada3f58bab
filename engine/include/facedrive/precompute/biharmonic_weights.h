#pragma once
/// \file biharmonic_weights.h
/// Screened biharmonic interpolation of the feature displacements over the mesh (an
/// improvement beyond the paper, docs/FIDELITY.md): the displacement field u that
/// minimises  integral |Laplacian u|^2 + |u|^2 / l^4  with u = s_i at the feature
/// vertices. It is smooth across PBW's cell boundaries, follows the surface (the
/// mouth and eye holes separate what they separate), and fades to rest a few
/// screening lengths l away from every feature (back of the head, neck).
/// Linear in s: u(p) = sum_i W(p, i) s_i, precomputed as the K largest weights per vertex.

#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/mesh/prolongation.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/rig_tables.h>
#include <facedrive/runtime/subset_solver.h>

namespace fd {

struct BiharmonicOptions {
    /// Screening length l in mesh units; 0: the mean distance from a feature point to its
    /// nearest neighbour (the best on facecap_dev, docs/FIDELITY.md), or the mesh's
    /// bounding-box diagonal for a single feature; infinity: none.
    double screeningLength = 0.0;
};

/// Seconds spent in the parts of BiharmonicWeights::compute.
struct BiharmonicTimings {
    double assemble = 0;   ///< the energy matrix and its split into free and feature vertices
    double factorise = 0;  ///< the sparse Cholesky factorisation of the free block
    double solve = 0;      ///< a weight column per feature, the features' energy, and the carrying to a finer mesh
};

class BiharmonicWeights {
public:
    /// Factorises the discrete energy (cotangent Laplacian L, lumped mass M:
    /// L M^-1 L + M / l^4) on the vertices that are not features and solves for one
    /// weight column per feature. Needs at least one feature per connected component
    /// when l is infinite. With `toFiner`, `mesh` is a simplified mesh and the weights
    /// are read at the vertices of the fine one it was made from (whose feature vertices
    /// are coarse vertices, so they keep weight 1 on their feature).
    static Result<BiharmonicWeights> compute(const Mesh& mesh, const std::vector<int>& featureVertices, const BiharmonicOptions& options,
                                             BiharmonicTimings* timings = nullptr, const Prolongation* toFiner = nullptr);

    /// #V x K feature indices and weights, row-major; unused slots are feature 0 with weight 0.
    const std::vector<int>& feature() const { return m_feature; }
    const std::vector<double>& weight() const { return m_weight; }
    double screeningLength() const { return m_length; }
    /// Weights computed over surface points, re-indexed to the file's vertices.
    void spreadToVertices(const SurfacePoints& points);

    /// `values` (n x 3) with the missing (NaN) rows replaced by the values that minimise
    /// the energy given the others: the same field as a rig built without the missing
    /// features (SubsetSolver::completeMissing over the n x n energy). All missing: zero.
    Result<Eigen::MatrixX3d> complete(const Eigen::MatrixX3d& values) const { return m_energy.completeMissing(values); }
    /// The energy of the interpolant as a function of the feature values: E(s) = s^T S s.
    const SubsetSolver& energy() const { return m_energy; }

private:
    BiharmonicWeights() = default;
    std::vector<int> m_feature;
    std::vector<double> m_weight;
    double m_length = 0.0;
    SubsetSolver m_energy;
};

}  // namespace fd
