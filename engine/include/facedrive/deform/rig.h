#pragma once
/// \file rig.h
/// Everything precomputed once per target face (docs/METHOD.md stage 0, 2a, 2b), and the
/// flat float tables the evaluators read.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/deform/biharmonic_weights.h>
#include <facedrive/geodesics/geodesics.h>
#include <facedrive/mesh/mesh.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/deform/pbw_weights.h>
#include <facedrive/deform/rbf_system.h>
#include <facedrive/core/result.h>
#include <facedrive/mesh/vertex_normals.h>

namespace fd {

/// A named feature point sitting on a mesh vertex (0-based index).
struct FeaturePoint {
    std::string name;
    int vertex = -1;
};

/// Choices of the precompute; every ambiguous reading of docs/METHOD.md is one of these.
struct RigOptions {
    GeodesicOptions geodesics;
    PbwOptions pbw;
    RadialKernel grbfKernel = RadialKernel::Multiquadric;  ///< our reading of Rhee et al.'s kernel
    bool buildGrbf = true;  ///< the dense #V x n geodesic table that only GRBF needs
    BiharmonicOptions biharmonic;
    bool buildBiharmonic = true;  ///< the sparse factorisation that only the biharmonic method needs
};

/// Flat, float, evaluator-ready copy of a rig (what the GPU uploads). Row-major.
struct RigTables {
    int vertexCount = 0;
    int featureCount = 0;
    std::vector<float> restPositions;  ///< #V x 3
    /// The rest positions again as x, y, z arrays padded to a multiple of 16 vertices
    /// (repeating the last), for the CPU evaluator's SIMD loops.
    std::vector<float> restX, restY, restZ;
    std::vector<float> featureRest;    ///< n x 3, m_i
    std::vector<int> pbwFeature;       ///< #V x 3, -1 for unused slots
    std::vector<float> pbwWeight;      ///< #V x 3
    std::vector<float> globalRadiusSquared;  ///< n, r_j^2 of the multiquadric psi_j
    std::vector<float> grbfDistance;   ///< #V x n geodesics G(p, j), empty without GRBF
    std::vector<float> grbfRadiusSquared;    ///< n
    RadialKernel grbfKernel = RadialKernel::Multiquadric;
    std::vector<int> biharmonicFeature;    ///< #V x kBiharmonicWeightsPerVertex, empty without it
    std::vector<float> biharmonicWeight;   ///< #V x kBiharmonicWeightsPerVertex
    VertexFanTable vertexFans;         ///< for normals
};

/// Seconds spent in each precompute stage.
struct RigTimings {
    double geodesics = 0, pbw = 0, rbf = 0, biharmonic = 0, tables = 0;
    double total() const { return geodesics + pbw + rbf + biharmonic + tables; }
};

/// The immutable bundle built once per target face.
/// Seams are welded for the precompute (facedrive/mesh/seams.h): every per-vertex member
/// is in the file's vertex order, and the vertices of one surface point get the same
/// rest position, weights and normal fan, so they always move together.
struct Rig {
    Mesh mesh;                           ///< as given (the file's vertices)
    SurfacePoints surfacePoints;         ///< the file's vertices grouped into surface points
    std::vector<FeaturePoint> features;
    RigOptions options;
    Eigen::MatrixX3d featureRest;        ///< n x 3, m_i (rest positions of feature vertices)
    Eigen::MatrixX3d restPositions;      ///< #V x 3: each vertex at its surface point (== mesh without seams)
    Eigen::MatrixXd geodesics;           ///< #V x n, G(p, i)
    Eigen::MatrixXd featureGeodesics;    ///< n x n, g_ij = G(vertex(m_i), j)
    PbwTable pbw;
    std::optional<RbfSystem> global;     ///< Psi_ij = psi_j(|m_i - m_j|), Euclidean
    std::optional<RbfSystem> grbf;       ///< psi_j(g_ij), geodesic
    std::optional<BiharmonicWeights> biharmonic;
    RigTables tables;
    RigTimings timings;

    int featureCount() const { return static_cast<int>(features.size()); }
    /// Index of the feature named `name`, or -1.
    int featureIndex(const std::string& name) const;

    /// Validates the features (at least two, in range, distinct vertices, distinct
    /// positions) and runs the whole precompute on the mesh with its seams welded. The
    /// mesh must have passed checkMesh; so must its welded form (checked here).
    static Result<Rig> build(const Mesh& mesh, const std::vector<FeaturePoint>& features, const RigOptions& options = {});
};

}  // namespace fd
