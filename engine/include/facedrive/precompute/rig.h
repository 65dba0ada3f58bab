#pragma once
/// \file rig.h
/// Everything precomputed once per target face (docs/METHOD.md stage 0, 2a, 2b), ending in
/// the runtime the per-frame path reads (facedrive/runtime/rig_runtime.h).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/geodesics/geodesics.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/precompute/biharmonic_weights.h>
#include <facedrive/precompute/blendshape_rig.h>
#include <facedrive/precompute/pbw_weights.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// Choices of the precompute; every ambiguous reading of docs/METHOD.md is one of these.
struct RigOptions {
    GeodesicOptions geodesics;
    PbwOptions pbw;
    RadialKernel grbfKernel = RadialKernel::Multiquadric;  ///< our reading of Rhee et al.'s kernel
    bool buildGrbf = true;                                 ///< the dense #V x n geodesic table that only GRBF needs
    BiharmonicOptions biharmonic;
    bool buildBiharmonic = true;  ///< the sparse factorisation that only the biharmonic method needs
};

/// Seconds spent in each precompute stage.
struct RigTimings {
    double geodesics = 0, pbw = 0, rbf = 0, biharmonic = 0, tables = 0, blendshapes = 0;
    BiharmonicTimings biharmonicParts;  ///< within `biharmonic`
    double total() const { return geodesics + pbw + rbf + biharmonic + tables + blendshapes; }
};

/// The precompute of one target face: the runtime it makes (all the per-frame path
/// reads; keep that alone once built) and the intermediates tests and tools inspect.
/// Seams are welded for the precompute (facedrive/mesh/seams.h): every per-vertex member
/// is in the file's vertex order, and the vertices of one surface point get the same
/// rest position, weights and normal fan, so they always move together.
struct Rig {
    RigRuntime runtime;
    SurfacePoints surfacePoints;  ///< the file's vertices grouped into surface points
    RigOptions options;
    Eigen::MatrixX3d restPositions;  ///< #V x 3: each vertex at its surface point (== mesh without seams)
    Eigen::MatrixXd geodesics;       ///< #V x n, G(p, i)
    PbwTable pbw;
    std::optional<double> biharmonicScreeningLength;  ///< the length used, when built
    std::optional<BlendshapeReport> blendshapes;      ///< what became of the basis, when given
    RigTimings timings;

    /// Validates the features (at least two, in range, distinct vertices, distinct
    /// positions) and runs the whole precompute on the mesh with its seams welded; with
    /// `blendshapes`, the basis too (facedrive/precompute/blendshape_rig.h). The mesh must
    /// have passed checkMesh; so must its welded form (checked here).
    static Result<Rig> build(const Mesh& mesh, const std::vector<FeaturePoint>& features, const RigOptions& options = {},
                             const BlendshapeSet* blendshapes = nullptr);
};

}  // namespace fd
