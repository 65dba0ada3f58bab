#pragma once
/// \file rig_tables.h
/// The flat float tables the evaluators read, one rig's worth (what the GPU uploads).

#include <vector>

#include <facedrive/deform/rbf_kernels.h>
#include <facedrive/mesh/vertex_normals.h>

namespace fd {

/// Biharmonic weights kept per vertex; the dropped ones are tiny (docs/FIDELITY.md).
inline constexpr int kBiharmonicWeightsPerVertex = 16;

/// Flat, float, evaluator-ready copy of a rig. Row-major.
struct RigTables {
    int vertexCount = 0;
    int featureCount = 0;
    std::vector<float> restPositions;  ///< #V x 3
    /// The rest positions again as x, y, z arrays padded to a multiple of 16 vertices
    /// (repeating the last), for the CPU evaluator's SIMD loops (fillPaddedRest).
    std::vector<float> restX, restY, restZ;
    std::vector<float> featureRest;    ///< n x 3, m_i
    std::vector<int> pbwFeature;       ///< #V x 3, -1 for unused slots; slot 0 is the dominant feature
    std::vector<float> pbwWeight;      ///< #V x 3
    std::vector<float> globalRadiusSquared;  ///< n, r_j^2 of the multiquadric psi_j
    std::vector<float> grbfDistance;   ///< #V x n geodesics G(p, j), empty without GRBF
    std::vector<float> grbfRadiusSquared;    ///< n
    RadialKernel grbfKernel = RadialKernel::Multiquadric;
    std::vector<int> biharmonicFeature;    ///< #V x kBiharmonicWeightsPerVertex, empty without it
    std::vector<float> biharmonicWeight;   ///< #V x kBiharmonicWeightsPerVertex
    VertexFanTable vertexFans;         ///< for normals
};

/// Fills restX, restY, restZ from restPositions.
void fillPaddedRest(RigTables& tables);

}  // namespace fd
