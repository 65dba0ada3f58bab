#pragma once
/// \file vertex_normals.h
/// Area-weighted vertex normals by gathering over each vertex's faces (no atomics,
/// the same scheme the GPU shader uses).

#include <vector>

#include <Eigen/Core>

namespace fd {

/// CSR list of the triangles around each vertex: faces[offsets[v] .. offsets[v+1]).
struct VertexFaceTable {
    std::vector<int> offsets;  ///< #V + 1
    std::vector<int> faces;    ///< 3 #F entries in all
};

/// Builds the table for #F x 3 triangles over vertexCount vertices.
VertexFaceTable buildVertexFaceTable(const Eigen::MatrixX3i& triangles, int vertexCount);

/// Unit normals (sum of incident face area-normals, normalised; 0 where the sum is 0).
/// positions and normals are #V x 3 float, row-major, tightly packed.
void computeVertexNormals(const float* positions, const int* triangles, const VertexFaceTable& table, int vertexCount,
                          float* normals);

}  // namespace fd
