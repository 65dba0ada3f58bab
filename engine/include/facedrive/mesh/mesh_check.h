#pragma once
/// \file mesh_check.h
/// Validity checks the precompute relies on, and a human-readable mesh report.

#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>

namespace fd {

/// Fails, naming the first offending element (file and line when `source` is given),
/// on: non-finite coordinates, indices out of range, degenerate triangles (repeated
/// vertex or zero area), duplicate triangles, non-manifold edges (more than two faces)
/// and isolated vertices (used by no triangle). Boundaries (holes) are allowed.
Result<void> checkMesh(const Mesh& mesh, const MeshSourceMap* source = nullptr);

/// Summary of a mesh for `facedrive info`.
/// Topology is that of the surface, seams welded (facedrive/mesh/seams.h): what the
/// precompute sees.
struct MeshReport {
    int vertices = 0;
    int surfacePoints = 0;     ///< vertices with seams welded
    int seamPoints = 0;        ///< surface points carried by two or more vertices
    int componentsAsFile = 0;  ///< connected components before welding (seams cut the surface)
    int triangles = 0;
    int edges = 0;
    int components = 0;
    int eulerCharacteristic = 0;
    double meanEdgeLength = 0.0;
    Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero();
    Eigen::Vector3d boundsMax = Eigen::Vector3d::Zero();
    std::vector<BoundaryLoop> boundaryLoops;  ///< longest first, as file vertices
};

/// Computes the report; the mesh must have passed checkMesh.
MeshReport describeMesh(const Mesh& mesh);

/// Multi-line text of the report, one boundary loop per line.
std::string formatMeshReport(const MeshReport& report);

}  // namespace fd
