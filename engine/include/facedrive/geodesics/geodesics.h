#pragma once
/// \file geodesics.h
/// Vertex-to-source geodesic distances with a choice of solver.

#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/geodesics/heat_geodesics.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

/// marching (default): front propagation with exact triangle unfolding; on Face Cap's
/// face against exact polyhedral geodesics it measured 0.98% mean / 2.75% p95 relative
/// error, the heat method 3.6% / 9.0% (docs/GEODESICS.md). heat: Crane et al. 2013,
/// docs/METHOD.md's method of choice, smoother but biased around holes.
enum class GeodesicMethod { Marching, Heat };

/// Solver choice and its parameters.
struct GeodesicOptions {
    GeodesicMethod method = GeodesicMethod::Marching;
    HeatGeodesicOptions heat;  ///< used by GeodesicMethod::Heat
};

/// #V x sources.size() distances (column k from sources[k]); +infinity where a vertex
/// is not connected to the source. The mesh must have passed checkMesh.
Result<Eigen::MatrixXd> computeGeodesics(const Mesh& mesh, const std::vector<int>& sources, const GeodesicOptions& options);

}  // namespace fd
