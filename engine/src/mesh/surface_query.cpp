#include <facedrive/mesh/surface_query.h>

#include <Eigen/Geometry>

namespace fd {

Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

Eigen::MatrixX3d areaWeightedNormals(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles) {
    Eigen::MatrixX3d normals = Eigen::MatrixX3d::Zero(vertices.rows(), 3);
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
        const Eigen::RowVector3d a = vertices.row(triangles(t, 0)), b = vertices.row(triangles(t, 1)), c = vertices.row(triangles(t, 2));
        const Eigen::RowVector3d n = (b - a).cross(c - a);
        for (int k = 0; k < 3; ++k) normals.row(triangles(t, k)) += n;
    }
    for (Eigen::Index i = 0; i < normals.rows(); ++i)
        if (normals.row(i).norm() > 0) normals.row(i).normalize();
    return normals;
}

SurfaceQuery::SurfaceQuery(const Mesh& file)
    : points(findSurfacePoints(file)), mesh(weldSeams(file, points)), faces(buildVertexFaceTable(mesh.triangles, mesh.vertexCount())),
      normals(areaWeightedNormals(mesh.vertices, mesh.triangles)), index(mesh.vertices) {}

Eigen::Vector3d SurfaceQuery::closest(const Eigen::Vector3d& q, int* nearestPoint, Eigen::Vector3d* normal, int* triangle) const {
    const int v = index.nearest(q);
    if (nearestPoint) *nearestPoint = v;
    Eigen::Vector3d best = mesh.vertices.row(v);
    if (normal) *normal = normals.row(v).transpose();
    if (triangle) *triangle = faces.offsets[v] < faces.offsets[v + 1] ? faces.faces[faces.offsets[v]] : -1;
    for (int k = faces.offsets[v]; k < faces.offsets[v + 1]; ++k) {
        const int f = faces.faces[k];
        const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)), b = mesh.vertices.row(mesh.triangles(f, 1)),
                              c = mesh.vertices.row(mesh.triangles(f, 2));
        const Eigen::Vector3d p = closestOnTriangle(q, a, b, c);
        if ((p - q).squaredNorm() < (best - q).squaredNorm()) {
            best = p;
            if (normal) *normal = (b - a).cross(c - a).normalized();
            if (triangle) *triangle = f;
        }
    }
    return best;
}

}  // namespace fd
