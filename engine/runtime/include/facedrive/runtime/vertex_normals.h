#pragma once
/// \file vertex_normals.h
/// Area-weighted vertex normals by gathering over each vertex's fan of triangles (no
/// atomics; the CPU evaluator and the GPU shader use the same table and formula).

#include <vector>

#include <Eigen/Core>

namespace fd {

/// Per vertex v, its one-ring ordered into fans: ring[offsets[v] .. offsets[v+1]) lists
/// neighbours r_0, r_1, ... such that each consecutive pair (r_i, r_i+1) that are both
/// >= 0 makes a counter-clockwise triangle (v, r_i, r_i+1). A closed fan repeats r_0 at
/// its end; -1 separates the fans of a vertex where the surface is pinched. One load
/// per triangle instead of three.
struct VertexFanTable {
    std::vector<int> offsets;  ///< #V + 1
    std::vector<int> ring;
};

/// Builds the fans of #F x 3 triangles over vertexCount vertices.
VertexFanTable buildVertexFanTable(const Eigen::MatrixX3i& triangles, int vertexCount);

/// Unit normals: the sum over fan triangles of (r_i - v) x (r_i+1 - v), normalised (0 where
/// the sum is 0). positions and normals are #V x 3 float, row-major, tightly packed.
void computeVertexNormals(const float* positions, const VertexFanTable& fans, int vertexCount, float* normals);

/// The same for vertices [first, end) only, on the calling thread (evaluators share the
/// threads out themselves, kNormalsChunk vertices at a time).
void computeVertexNormalRange(const float* positions, const VertexFanTable& fans, int first, int end, float* normals);

/// Vertices per unit of work when normals are shared out over threads.
inline constexpr int kNormalsChunk = 256;

/// CSR list of the triangles around each vertex: faces[offsets[v] .. offsets[v+1]).
struct VertexFaceTable {
    std::vector<int> offsets;  ///< #V + 1
    std::vector<int> faces;    ///< 3 #F entries in all
};

/// Builds the table for #F x 3 triangles over vertexCount vertices.
VertexFaceTable buildVertexFaceTable(const Eigen::MatrixX3i& triangles, int vertexCount);

}  // namespace fd
