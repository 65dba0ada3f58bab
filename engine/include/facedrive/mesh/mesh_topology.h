#pragma once
/// \file mesh_topology.h
/// The topology and size queries the precompute asks of a mesh.

#include <vector>

#include <Eigen/Core>

#include <facedrive/runtime/mesh.h>

namespace fd {

/// One closed chain of boundary edges (a hole: mouth, eye, neck).
struct BoundaryLoop {
    std::vector<int> vertices;  ///< in order along the loop
    double length = 0.0;        ///< sum of its edge lengths
};

/// Boundary loops of a mesh whose edges are manifold (at most two faces each).
std::vector<BoundaryLoop> boundaryLoops(const Mesh& mesh);

/// Per-vertex flag: true where the vertex lies on a boundary edge.
std::vector<bool> boundaryVertices(const Mesh& mesh);

/// Connected component id of every vertex (0..count-1); returns the count.
int connectedComponents(const Mesh& mesh, std::vector<int>& componentOfVertex);

/// Mean length of the mesh's unique edges.
double meanEdgeLength(const Mesh& mesh);

/// Length of the diagonal of the axis-aligned bounding box.
double boundingBoxDiagonal(const Eigen::MatrixX3d& points);

}  // namespace fd
