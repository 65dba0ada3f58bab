#pragma once
/// \file seams.h
/// Seams: exported assets split a surface point into several vertices wherever its UVs
/// or normals differ (almost every mesh from a DCC tool or glTF). facedrive treats the
/// vertices at one position as one surface point for every precompute (geodesics, PBW
/// cells, Laplacians, normals, rig fitting) and keeps the file's vertices in its outputs.

#include <vector>

#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/vertex_normals.h>

namespace fd {

/// Vertices closer than this fraction of the mean edge length are one surface point.
inline constexpr double kSeamTolerance = 1e-6;

/// The file's vertices grouped into surface points.
struct SurfacePoints {
    std::vector<int> pointOfVertex;  ///< #V: file vertex -> surface point, numbered in order of first vertex
    std::vector<int> vertexOfPoint;  ///< per surface point, its first file vertex
    int seamPoints = 0;              ///< surface points carried by two or more vertices
    int pointCount() const { return static_cast<int>(vertexOfPoint.size()); }
    bool hasSeams() const { return seamPoints > 0; }
};

/// Groups vertices within `relativeTolerance` x the mean edge length of each other.
SurfacePoints findSurfacePoints(const Mesh& mesh, double relativeTolerance = kSeamTolerance);

/// The mesh over surface points: each point at its first vertex's position, triangles
/// renumbered. Without seams it equals `mesh`.
Mesh weldSeams(const Mesh& mesh, const SurfacePoints& points);

/// A per-surface-point table (rows x width, row-major) spread back to the file's vertices.
template <class T>
std::vector<T> spreadToVertices(const std::vector<T>& perPoint, const SurfacePoints& points, int width) {
    std::vector<T> out(points.pointOfVertex.size() * static_cast<size_t>(width));
    for (size_t v = 0; v < points.pointOfVertex.size(); ++v)
        for (int k = 0; k < width; ++k) out[v * width + k] = perPoint[static_cast<size_t>(points.pointOfVertex[v]) * width + k];
    return out;
}

/// Fans built over surface points, for the file's vertices: each vertex gets its point's
/// fans, each neighbour named by that point's first vertex (all of a point's vertices
/// share one position, so any of them would do).
VertexFanTable spreadFansToVertices(const VertexFanTable& perPoint, const SurfacePoints& points);

/// The fans of `mesh` with its seams welded (the normals' table): duplicates of a point
/// get the same normal.
VertexFanTable buildWeldedVertexFans(const Mesh& mesh, const SurfacePoints& points);

}  // namespace fd
