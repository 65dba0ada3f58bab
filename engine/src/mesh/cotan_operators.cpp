#include <facedrive/mesh/cotan_operators.h>

#include <vector>
#include <Eigen/Geometry>

namespace fd {
namespace {

Eigen::Vector3d corner(const Mesh& mesh, int f, int c) { return mesh.vertices.row(mesh.triangles(f, c)); }

}  // namespace

TriangleGeometry triangleGeometry(const Mesh& mesh) {
    const int nf = mesh.triangleCount();
    TriangleGeometry g;
    g.gradientBasis.resize(nf, 9);
    g.cotangents.resize(nf, 3);
    for (int f = 0; f < nf; ++f) {
        const Eigen::Vector3d p[3] = {corner(mesh, f, 0), corner(mesh, f, 1), corner(mesh, f, 2)};
        const Eigen::Vector3d areaNormal = (p[1] - p[0]).cross(p[2] - p[0]);  // |.| = 2A
        const double doubleArea = areaNormal.norm();
        const Eigen::Vector3d n = areaNormal / doubleArea;
        for (int c = 0; c < 3; ++c) {
            const Eigen::Vector3d& a = p[c];
            const Eigen::Vector3d& b = p[(c + 1) % 3];
            const Eigen::Vector3d& d = p[(c + 2) % 3];
            // Edge opposite corner c, oriented counter-clockwise.
            const Eigen::Vector3d opposite = d - b;
            g.gradientBasis.block<1, 3>(f, 3 * c) = n.cross(opposite) / doubleArea;
            const Eigen::Vector3d u = b - a, v = d - a;
            g.cotangents(f, c) = u.dot(v) / u.cross(v).norm();
        }
    }
    return g;
}

Eigen::SparseMatrix<double> cotanLaplacian(const Mesh& mesh) {
    const TriangleGeometry g = triangleGeometry(mesh);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<size_t>(mesh.triangleCount()) * 12);
    for (int f = 0; f < mesh.triangleCount(); ++f)
        for (int c = 0; c < 3; ++c) {
            // The angle at corner c faces edge (i, j).
            const int i = mesh.triangles(f, (c + 1) % 3), j = mesh.triangles(f, (c + 2) % 3);
            const double w = 0.5 * g.cotangents(f, c);
            entries.emplace_back(i, j, -w);
            entries.emplace_back(j, i, -w);
            entries.emplace_back(i, i, w);
            entries.emplace_back(j, j, w);
        }
    Eigen::SparseMatrix<double> L(mesh.vertexCount(), mesh.vertexCount());
    L.setFromTriplets(entries.begin(), entries.end());
    return L;
}

Eigen::VectorXd lumpedMass(const Mesh& mesh) {
    Eigen::VectorXd mass = Eigen::VectorXd::Zero(mesh.vertexCount());
    for (int f = 0; f < mesh.triangleCount(); ++f) {
        const double area = 0.5 * (corner(mesh, f, 1) - corner(mesh, f, 0)).cross(corner(mesh, f, 2) - corner(mesh, f, 0)).norm();
        for (int c = 0; c < 3; ++c) mass[mesh.triangles(f, c)] += area / 3.0;
    }
    return mass;
}

Eigen::VectorXd divergenceOfNormalizedGradient(const Mesh& mesh, const TriangleGeometry& g, const Eigen::Ref<const Eigen::VectorXd>& u) {
    Eigen::VectorXd div = Eigen::VectorXd::Zero(mesh.vertexCount());
    for (int f = 0; f < mesh.triangleCount(); ++f) {
        const int v[3] = {mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2)};
        Eigen::Vector3d grad = Eigen::Vector3d::Zero();
        for (int c = 0; c < 3; ++c) grad += u[v[c]] * g.gradientBasis.block<1, 3>(f, 3 * c).transpose();
        const double norm = grad.norm();
        if (!(norm > 0.0)) continue;
        const Eigen::Vector3d X = -grad / norm;
        const Eigen::Vector3d p[3] = {corner(mesh, f, 0), corner(mesh, f, 1), corner(mesh, f, 2)};
        for (int c = 0; c < 3; ++c) {
            const int next = (c + 1) % 3, prev = (c + 2) % 3;
            // 1/2 (cot(angle at prev) * e_next . X + cot(angle at next) * e_prev . X), e from corner c.
            div[v[c]] += 0.5 * (g.cotangents(f, prev) * (p[next] - p[c]).dot(X) + g.cotangents(f, next) * (p[prev] - p[c]).dot(X));
        }
    }
    return div;
}

}  // namespace fd
