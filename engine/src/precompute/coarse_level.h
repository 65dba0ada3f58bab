#pragma once
// The precompute of a dense surface on a simplified copy of it (docs/MULTILEVEL.md).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <facedrive/mesh/mesh_simplification.h>
#include <facedrive/mesh/prolongation.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

struct CoarseLevel {
    SimplifiedMesh simplified;
    std::vector<int> features;  ///< the features' points on the copy
    Prolongation toSurface;
};

/// The copy of `surface` with about `targetVertices` points that keeps `features`; none
/// where it fails the checks the precompute relies on (the surface is then solved whole).
std::optional<CoarseLevel> makeCoarseLevel(const Mesh& surface, const std::vector<int>& features, int targetVertices);

/// Geodesics carried from the copy are within its resolution of the surface's own, but a
/// PBW cell's edge is where two features' distances are equal, and a small error moves
/// it. Each feature's distances are solved again on the surface (marching, truncated)
/// over the cells PBW reads them in, its own and its neighbours', with a margin: PBW
/// then sees the distances of a full-resolution solve.
void refineGeodesicsWherePbwReads(const Mesh& surface, const std::vector<int>& features, Eigen::MatrixXd& geodesics);

}  // namespace fd
