#pragma once
/// \file blendshape_rig.h
/// A blendshape basis made part of a rig's precompute: welded like every per-vertex table
/// (the vertices of one surface point move together), the features' rows for the weights'
/// solve, and the sparse blocks the evaluators read (docs/BLENDSHAPES.md).

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// Shapes as a basis file gives them: per shape, every vertex's displacement at weight 1,
/// in the mesh's vertex order and the rig's units.
struct BlendshapeSet {
    std::vector<std::string> names;
    std::vector<Eigen::MatrixX3d> deltas;  ///< per shape #V x 3
    std::string source;                    ///< the file or folder, for messages
};

/// What the precompute made of a basis, for the report.
struct BlendshapeReport {
    int shapes = 0;
    std::vector<std::string> silent;  ///< shapes that move no feature: the markers cannot call for them
    int seamPoints = 0;               ///< surface points whose vertices the basis moved apart (then averaged)
    size_t tableEntries = 0;          ///< (block, shape) entries of the evaluators' table
    double fill = 0.0;                ///< entries over blocks x shapes: the table's share of a dense one
};

/// The shapes of `set` that move none of `features` by more than 1e-7 of the mesh's size
/// (the markers cannot call for them).
std::vector<std::string> silentShapes(const BlendshapeSet& set, const Mesh& mesh, const std::vector<FeaturePoint>& features);

/// Checks `set` (one shape at least, names unique and not empty, every shape #V x 3 and
/// finite; errors name the source, the shape and the problem), welds it over `points`,
/// and fills `runtime.blendshapes` and `runtime.tables.blendshapes` (the features must be
/// in place). Deltas smaller than 1e-7 of the mesh's size are no motion.
Result<BlendshapeReport> addBlendshapes(RigRuntime& runtime, const SurfacePoints& points, const BlendshapeSet& set);

}  // namespace fd
