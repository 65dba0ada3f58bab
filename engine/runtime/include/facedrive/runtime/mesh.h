#pragma once
/// \file mesh.h
/// Triangle mesh as flat arrays: what a rig's runtime keeps of its face. The topology
/// queries the precompute asks of it live in facedrive/mesh/mesh_topology.h.

#include <Eigen/Core>

namespace fd {

/// #V x 3 positions (double, rows are vertices in file order) and #F x 3 triangles
/// (0-based vertex indices, counter-clockwise seen from outside).
struct Mesh {
    Eigen::MatrixX3d vertices;
    Eigen::MatrixX3i triangles;

    int vertexCount() const { return static_cast<int>(vertices.rows()); }
    int triangleCount() const { return static_cast<int>(triangles.rows()); }
};

}  // namespace fd
