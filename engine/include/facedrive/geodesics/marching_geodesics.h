#pragma once
/// \file marching_geodesics.h
/// Geodesic distances by front propagation with exact triangle unfolding: a Dijkstra-
/// ordered front, where each triangle update places the virtual source in the unfolded
/// plane of the triangle from the distances at two of its vertices (the intersection of
/// two circles, Novotni and Klein 2002) and takes the straight line to the third vertex
/// when it crosses the opposite edge, or a path through a vertex otherwise. Exact where
/// the surface between source and vertex unfolds flat; paths around holes bend at the
/// hole's boundary vertices, as true polyhedral geodesics do. Not the edge-path Dijkstra
/// the paper warns against.

#include <vector>

#include <Eigen/Core>

#include <facedrive/runtime/mesh.h>

namespace fd {

/// Per-mesh adjacency for front propagation; queries are independent and thread-safe.
class MarchingGeodesicSolver {
public:
    /// The mesh must have passed checkMesh; it is copied.
    explicit MarchingGeodesicSolver(const Mesh& mesh);

    /// #V x sources.size() distances (one column per source, sources in parallel).
    /// Unreachable vertices (other components) get +infinity.
    Eigen::MatrixXd distances(const std::vector<int>& sources) const;

    /// Distances from one source vertex into `out` (#V).
    void distancesFrom(int source, double* out) const;

    /// Distances from one source up to `radius`: the vertices the front reaches within it
    /// get theirs in `out` (#V), exactly as distancesFrom's; the others keep what `out`
    /// held. The front's work is that of the vertices within the radius (its buffers are
    /// still #V).
    void distancesWithin(int source, double radius, double* out) const;

private:
    /// The front from `source` over tentative distances `d` (+infinity where unknown),
    /// finalising vertices in `done` up to `radius`.
    void propagate(int source, double radius, double* d, char* done) const;

    Mesh m_mesh;
    std::vector<int> m_faceOffsets, m_faces;  // CSR: triangles around each vertex
};

}  // namespace fd
