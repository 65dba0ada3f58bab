#include <facedrive/mesh/seams.h>

#include <algorithm>

#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/numerics/point_index.h>

namespace fd {

SurfacePoints findSurfacePoints(const Mesh& mesh, double relativeTolerance) {
    const int nv = mesh.vertexCount();
    SurfacePoints points;
    points.pointOfVertex.assign(static_cast<size_t>(nv), -1);
    const double tolerance = relativeTolerance * (mesh.triangleCount() > 0 ? meanEdgeLength(mesh) : 0.0);
    const PointIndex index(mesh.vertices);
    for (int v = 0; v < nv; ++v) {
        if (points.pointOfVertex[v] >= 0) continue;
        const int point = points.pointCount();
        points.vertexOfPoint.push_back(v);
        points.pointOfVertex[v] = point;
        std::vector<int> twins = index.within(mesh.vertices.row(v).transpose(), tolerance);
        int carried = 1;
        for (int w : twins)
            if (w != v && points.pointOfVertex[w] < 0) points.pointOfVertex[w] = point, ++carried;
        if (carried > 1) ++points.seamPoints;
    }
    return points;
}

Mesh weldSeams(const Mesh& mesh, const SurfacePoints& points) {
    if (!points.hasSeams()) return mesh;
    Mesh welded;
    welded.vertices.resize(points.pointCount(), 3);
    for (int p = 0; p < points.pointCount(); ++p) welded.vertices.row(p) = mesh.vertices.row(points.vertexOfPoint[p]);
    welded.triangles.resize(mesh.triangleCount(), 3);
    for (int t = 0; t < mesh.triangleCount(); ++t)
        for (int c = 0; c < 3; ++c) welded.triangles(t, c) = points.pointOfVertex[mesh.triangles(t, c)];
    return welded;
}

VertexFanTable spreadFansToVertices(const VertexFanTable& perPoint, const SurfacePoints& points) {
    VertexFanTable fans;
    fans.offsets.push_back(0);
    for (int point : points.pointOfVertex) {
        for (int k = perPoint.offsets[point]; k < perPoint.offsets[point + 1]; ++k) {
            const int r = perPoint.ring[k];
            fans.ring.push_back(r < 0 ? r : points.vertexOfPoint[r]);
        }
        fans.offsets.push_back(static_cast<int>(fans.ring.size()));
    }
    return fans;
}

VertexFanTable buildWeldedVertexFans(const Mesh& mesh, const SurfacePoints& points) {
    if (!points.hasSeams()) return buildVertexFanTable(mesh.triangles, mesh.vertexCount());
    return spreadFansToVertices(buildVertexFanTable(weldSeams(mesh, points).triangles, points.pointCount()), points);
}

}  // namespace fd
