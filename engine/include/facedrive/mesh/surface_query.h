#pragma once
/// \file surface_query.h
/// Closest points on a mesh's surface (its seams welded): what aligning markers to a head
/// and registering a template onto it ask, over and over.
#include <Eigen/Core>

#include <facedrive/mesh/seams.h>
#include <facedrive/numerics/point_index.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/vertex_normals.h>

namespace fd {

/// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Unit area-weighted vertex normals (zero for a vertex no triangle with an area holds).
Eigen::MatrixX3d areaWeightedNormals(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles);

/// The welded surface and its index. Not movable: the index refers to the welded positions.
struct SurfaceQuery {
    SurfacePoints points;
    Mesh mesh;  ///< welded; its triangles are the file's, in the file's order
    VertexFaceTable faces;
    Eigen::MatrixX3d normals;  ///< per surface point, area-weighted, unit
    PointIndex index;

    explicit SurfaceQuery(const Mesh& file);
    SurfaceQuery(const SurfaceQuery&) = delete;
    SurfaceQuery& operator=(const SurfaceQuery&) = delete;

    /// Closest point on the triangles around the nearest surface point; that point in
    /// `nearestPoint`, the unit normal of the triangle it lies on in `normal`, the
    /// triangle in `triangle` (-1 when the nearest point itself is closest and has none).
    Eigen::Vector3d closest(const Eigen::Vector3d& q, int* nearestPoint = nullptr, Eigen::Vector3d* normal = nullptr, int* triangle = nullptr) const;
};

}  // namespace fd
