#include <facedrive/precompute/deformation_transfer.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/mesh/surface_query.h>
#include <facedrive/numerics/sparse_cholesky.h>

namespace fd {
namespace {

/// Sumner and Popovic's frame of a triangle: two edges and the normal scaled to their size.
Eigen::Matrix3d triangleFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d e1 = b - a, e2 = c - a, n = e1.cross(e2);
    Eigen::Matrix3d frame;
    frame << e1, e2, n / std::sqrt(std::max(n.norm(), 1e-300));
    return frame;
}

double smoothFade(double distance, double reach) {  // 1 within reach, 0 beyond 2 reach
    const double x = std::clamp((distance - reach) / reach, 0.0, 1.0);
    return 1.0 - x * x * (3.0 - 2.0 * x);
}

}  // namespace

Result<TransferredShapes> transferShapes(const Mesh& templateRest, const BlendshapeSet& shapes, const Eigen::MatrixX3d& registered, const Mesh& head,
                                         const TransferOptions& options) {
    const int K = static_cast<int>(shapes.names.size());
    // The head welded: a seam's vertices are one unknown.
    const SurfacePoints points = findSurfacePoints(head);
    const Mesh welded = weldSeams(head, points);
    const int V = welded.vertexCount(), T = welded.triangleCount();
    const double edge = meanEdgeLength(welded);
    Mesh registeredMesh{registered, templateRest.triangles};
    // Within two edges of the coarser mesh: a finer head must not fall between the template's triangles.
    const double reach = options.reach > 0 ? options.reach : 2.0 * std::max(edge, meanEdgeLength(registeredMesh));
    const SurfaceQuery onTemplate(registeredMesh);

    // Each template triangle's deformation gradient per shape (rest frame inverted once).
    std::vector<Eigen::Matrix3d> restInverse(templateRest.triangleCount());
    for (int t = 0; t < templateRest.triangleCount(); ++t) {
        const auto& tri = templateRest.triangles.row(t);
        const Eigen::Matrix3d frame = triangleFrame(templateRest.vertices.row(tri[0]), templateRest.vertices.row(tri[1]), templateRest.vertices.row(tri[2]));
        restInverse[t] = std::abs(frame.determinant()) > 0 ? Eigen::Matrix3d(frame.inverse()) : Eigen::Matrix3d::Zero();
    }
    const auto gradientOf = [&](int shape, int t) -> Eigen::Matrix3d {
        const auto& tri = templateRest.triangles.row(t);
        const Eigen::MatrixX3d& d = shapes.deltas[shape];
        const Eigen::Vector3d a = templateRest.vertices.row(tri[0]) + d.row(tri[0]), b = templateRest.vertices.row(tri[1]) + d.row(tri[1]),
                              c = templateRest.vertices.row(tri[2]) + d.row(tri[2]);
        if (restInverse[t].isZero()) return Eigen::Matrix3d::Identity();  // a degenerate template triangle carries nothing
        return triangleFrame(a, b, c) * restInverse[t];
    };

    // The head's gradient operator: per triangle, each corner's hat-function gradient.
    std::vector<std::array<Eigen::Vector3d, 3>> grad(T);
    std::vector<double> area(T);
    std::vector<Eigen::Matrix3d> tangent(T);
    std::vector<int> partner(T, -1);
    std::vector<double> weight(T, 0.0);
    Eigen::VectorXd mass = Eigen::VectorXd::Zero(V);
    std::vector<Eigen::Triplet<double>> entries;
    for (int t = 0; t < T; ++t) {
        const auto& tri = welded.triangles.row(t);
        const Eigen::Vector3d p[3] = {welded.vertices.row(tri[0]), welded.vertices.row(tri[1]), welded.vertices.row(tri[2])};
        const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
        area[t] = 0.5 * cross.norm();
        if (!(area[t] > 0)) continue;  // a degenerate triangle carries nothing
        const Eigen::Vector3d n = cross.normalized();
        tangent[t] = Eigen::Matrix3d::Identity() - n * n.transpose();
        for (int k = 0; k < 3; ++k) grad[t][k] = n.cross(p[(k + 2) % 3] - p[(k + 1) % 3]) / (2.0 * area[t]);
        for (int i = 0; i < 3; ++i) {
            mass[tri[i]] += area[t] / 3.0;
            for (int j = 0; j < 3; ++j) entries.emplace_back(tri[i], tri[j], area[t] * grad[t][i].dot(grad[t][j]));
        }
        // Its partner: the registered template's triangle nearest its centre, facing the same way.
        int nearestTriangle = -1;
        Eigen::Vector3d normal;
        const Eigen::Vector3d centre = (p[0] + p[1] + p[2]) / 3.0;
        const Eigen::Vector3d on = onTemplate.closest(centre, nullptr, &normal, &nearestTriangle);
        if (nearestTriangle < 0) continue;
        const double facing = std::clamp((normal.dot(n) - 0.3) / 0.4, 0.0, 1.0);
        partner[t] = nearestTriangle;
        weight[t] = smoothFade((on - centre).norm(), reach) * facing;
    }
    const double epsilon = options.screening / (edge * edge);
    Eigen::SparseMatrix<double> system(V, V);
    system.setFromTriplets(entries.begin(), entries.end());
    for (int v = 0; v < V; ++v) system.coeffRef(v, v) += epsilon * std::max(mass[v], 1e-9 * edge * edge);  // a vertex no triangle holds stays put
    auto factor = SparseCholesky::factorise(system);
    if (!factor) return prefixed(factor.error(), "deformation transfer: ");

    // The template's displacements carried to each head vertex (the screening's target).
    std::vector<int> vertexTriangle(V, -1);
    std::vector<Eigen::Vector3d> barycentric(V);
    std::vector<double> vertexWeight(V, 0.0);
    for (int v = 0; v < V; ++v) {
        int nearestTriangle = -1;
        const Eigen::Vector3d q = welded.vertices.row(v);
        const Eigen::Vector3d on = onTemplate.closest(q, nullptr, nullptr, &nearestTriangle);
        if (nearestTriangle < 0) continue;
        const auto& tri = templateRest.triangles.row(nearestTriangle);
        const Eigen::Vector3d a = registered.row(tri[0]), b = registered.row(tri[1]), c = registered.row(tri[2]);
        // Barycentric coordinates of `on` in (a, b, c).
        const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = on - a;
        const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
        const double denominator = d00 * d11 - d01 * d01;
        if (!(std::abs(denominator) > 0)) continue;
        const double y = (d11 * d20 - d01 * d21) / denominator, z = (d00 * d21 - d01 * d20) / denominator;
        vertexTriangle[v] = nearestTriangle;
        barycentric[v] = Eigen::Vector3d(1.0 - y - z, y, z);
        vertexWeight[v] = smoothFade((on - q).norm(), reach);
    }

    TransferredShapes result;
    result.shapes.names = shapes.names;
    result.shapes.source = shapes.source;
    result.coverage.resize(head.vertexCount());
    for (int v = 0; v < head.vertexCount(); ++v) result.coverage[v] = vertexWeight[points.pointOfVertex[v]];
    for (int k = 0; k < K; ++k) {
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(V, 3);
        for (int t = 0; t < T; ++t) {
            if (!(weight[t] > 0)) continue;
            const Eigen::Matrix3d target = weight[t] * (gradientOf(k, partner[t]) - Eigen::Matrix3d::Identity()) * tangent[t];
            for (int i = 0; i < 3; ++i) rhs.row(welded.triangles(t, i)) += area[t] * (target * grad[t][i]).transpose();
        }
        for (int v = 0; v < V; ++v) {
            if (vertexTriangle[v] < 0 || !(vertexWeight[v] > 0)) continue;
            const auto& tri = templateRest.triangles.row(vertexTriangle[v]);
            const Eigen::RowVector3d carried = barycentric[v][0] * shapes.deltas[k].row(tri[0]) + barycentric[v][1] * shapes.deltas[k].row(tri[1]) +
                                               barycentric[v][2] * shapes.deltas[k].row(tri[2]);
            rhs.row(v) += epsilon * mass[v] * vertexWeight[v] * carried;
        }
        const Eigen::MatrixXd solved = factor->solve(rhs);
        Eigen::MatrixX3d deltas(head.vertexCount(), 3);
        for (int v = 0; v < head.vertexCount(); ++v) deltas.row(v) = solved.row(points.pointOfVertex[v]);
        result.templateMagnitude.push_back(shapes.deltas[k].rowwise().norm().maxCoeff());
        result.headMagnitude.push_back(deltas.rowwise().norm().maxCoeff());
        result.shapes.deltas.push_back(std::move(deltas));
    }
    return result;
}

}  // namespace fd
