#pragma once
/// \file rig.h
/// Everything precomputed once per target face (docs/METHOD.md stage 0, 2a, 2b), ending in
/// the runtime the per-frame path reads (facedrive/runtime/rig_runtime.h).

#include <functional>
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

/// Past this, a solve at full resolution grows faster than the mesh (docs/BENCHMARKS.md)
/// and no longer changes the face (docs/MULTILEVEL.md).
inline constexpr int kDefaultCoarseVertices = 120000;
/// Fewer would not resolve a face's features (tools refuse it).
inline constexpr int kMinimumCoarseVertices = 1000;

/// How far a precompute has come (RigOptions::progress): told as each stage starts, and
/// once more at the end with fraction 1.
struct PrecomputeProgress {
    double fraction = 0;       ///< of the whole precompute's expected time
    const char* stage = "";    ///< the stage starting, "done" at the end
    int points = 0;            ///< the surface's points
    int solvedPoints = 0;      ///< the points it solves on (fewer: a simplified copy)
    double expectedBytes = 0;  ///< estimatePrecomputeBytes
};

/// Choices of the precompute; every ambiguous reading of docs/METHOD.md is one of these.
struct RigOptions {
    GeodesicOptions geodesics;
    PbwOptions pbw;
    RadialKernel grbfKernel = RadialKernel::Multiquadric;  ///< our reading of Rhee et al.'s kernel
    bool buildGrbf = true;                                 ///< the dense #V x n geodesic table that only GRBF needs
    BiharmonicOptions biharmonic;
    bool buildBiharmonic = true;  ///< the sparse factorisation that only the biharmonic method needs
    /// A surface of more points than this has its geodesics and biharmonic weights solved
    /// on a simplified copy of about this many, and carried to every point, PBW's
    /// distances solved again at full resolution where PBW reads them; with buildGrbf the
    /// geodesics are solved at full resolution (docs/MULTILEVEL.md); 0: always at full
    /// resolution.
    int coarseVertices = kDefaultCoarseVertices;
    std::function<void(const PrecomputeProgress&)> progress;  ///< called from Rig::build's thread, when set
};

/// The peak memory Rig::build is expected to need for a surface of `points` points and
/// `features` features: a fit to the peaks docs/MULTILEVEL.md measured (60 features, 100k
/// to 1M points, within 10% of each), linear in the points and, of the solve, almost in
/// the points it solves on.
double estimatePrecomputeBytes(int points, int features, const RigOptions& options);

/// Seconds spent in each precompute stage, and the size it solved at.
struct RigTimings {
    int solvedPoints = 0;  ///< the points geodesics and biharmonic weights were solved on: the surface's, or its simplified copy's
    double coarsen = 0;    ///< the simplified copy and how its points map to the surface's (0 when none was made)
    double geodesics = 0, pbw = 0, rbf = 0, biharmonic = 0, tables = 0, blendshapes = 0;
    BiharmonicTimings biharmonicParts;  ///< within `biharmonic`
    double total() const { return coarsen + geodesics + pbw + rbf + biharmonic + tables + blendshapes; }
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
