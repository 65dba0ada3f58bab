#pragma once
/// \file mesh.h
/// Triangle mesh as flat arrays, with the topology queries the precompute needs.

#include <Eigen/Core>
#include <vector>

namespace fd {

/// #V x 3 positions (double, rows are vertices in file order) and #F x 3 triangles
/// (0-based vertex indices, counter-clockwise seen from outside).
struct Mesh {
    Eigen::MatrixX3d vertices;
    Eigen::MatrixX3i triangles;

    int vertexCount() const { return static_cast<int>(vertices.rows()); }
    int triangleCount() const { return static_cast<int>(triangles.rows()); }
};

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
