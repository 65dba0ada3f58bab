#pragma once
/// \file pbw_weights.h
/// Proximity-based weights for the local deformation (paper section 2.2.1, docs/METHOD.md
/// stage 2a): per vertex at most 3 (feature, weight) pairs, precomputed once.

#include <array>
#include <vector>

#include <Eigen/Core>

#include <facedrive/runtime/mesh.h>

namespace fd {

/// The two readings of the scrambled weight formulas (paper eq. 6, 7).
enum class PbwWeightReading {
    Cos,  ///< w = cos(pi/2 * min(1, G/d)): dominant weighs 1 on itself (default)
    Sin,  ///< w = sin(pi/2 * min(1, G/d)): the literal scramble, clamped to [0, 1]
};

/// Options of the PBW precompute.
struct PbwOptions {
    PbwWeightReading reading = PbwWeightReading::Cos;
};

/// #V x 3 table; unused slots have feature -1 and weight 0. Slot 0 is the dominant.
struct PbwTable {
    std::vector<std::array<int, 3>> feature;
    std::vector<std::array<double, 3>> weight;
};

/// Dominant feature (geodesic Voronoi cell) of every vertex: argmin_i G(p, i).
std::vector<int> dominantFeatures(const Eigen::MatrixXd& geodesics);

/// For each feature, the features whose cells share a mesh edge with its cell.
std::vector<std::vector<int>> neighboringCells(const Mesh& mesh, const std::vector<int>& dominant, int featureCount);

/// Builds the table. `geodesics` is #V x n (vertex to feature), `featureVertices` the
/// n feature vertex indices. Euclidean quantities use the mesh's rest positions.
PbwTable computePbwWeights(const Mesh& mesh, const std::vector<int>& featureVertices, const Eigen::MatrixXd& geodesics, const PbwOptions& options = {});

}  // namespace fd
