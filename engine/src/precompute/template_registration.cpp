#include <facedrive/precompute/template_registration.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/SparseCore>

#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/numerics/sparse_cholesky.h>

namespace fd {
namespace {

std::vector<std::pair<int, int>> edgesOf(const Eigen::MatrixX3i& triangles) {
    std::set<std::pair<int, int>> edges;
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = triangles(t, k), b = triangles(t, (k + 1) % 3);
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    return {edges.begin(), edges.end()};
}

}  // namespace

Result<Registration> registerTemplate(const Mesh& templateMesh, const SurfaceQuery& head, const RegistrationOptions& options) {
    // The template welded (a seam's vertices move as one), normalised: the stiffness's
    // weights are relative to a unit-sized face.
    const SurfacePoints points = findSurfacePoints(templateMesh);
    const Mesh welded = weldSeams(templateMesh, points);
    const int n = welded.vertexCount();
    const Eigen::RowVector3d center = welded.vertices.colwise().mean();
    const double size = boundingBoxDiagonal(welded.vertices);
    if (!(size > 0)) return makeError(ErrorCode::InvalidInput, "the template has no extent");
    const Eigen::MatrixX3d rest = (welded.vertices.rowwise() - center) / size;
    const std::vector<std::pair<int, int>> edges = edgesOf(welded.triangles);
    const std::vector<bool> headBoundary = boundaryVertices(head.mesh);
    const double cosLimit = std::cos(options.maxNormalAngleDegrees * M_PI / 180.0);
    std::vector<std::pair<int, Eigen::RowVector3d>> landmarks;
    for (const auto& [vertex, point] : options.landmarks) {
        if (vertex < 0 || vertex >= templateMesh.vertexCount())
            return makeOptionError(ErrorCode::InvalidInput, "landmarks", "template vertex " + std::to_string(vertex) + " does not exist");
        landmarks.push_back({points.pointOfVertex[vertex], (point.transpose() - center) / size});
    }

    Eigen::MatrixX3d current = rest;
    std::vector<bool> pulled(n, false);
    std::vector<Eigen::Triplet<double>> stiff;
    for (const auto& [i, j] : edges)
        for (int c = 0; c < 4; ++c) {
            stiff.emplace_back(4 * i + c, 4 * i + c, 1.0), stiff.emplace_back(4 * j + c, 4 * j + c, 1.0);
            stiff.emplace_back(4 * i + c, 4 * j + c, -1.0), stiff.emplace_back(4 * j + c, 4 * i + c, -1.0);
        }
    Eigen::SparseMatrix<double> stiffness(4 * n, 4 * n);
    stiffness.setFromTriplets(stiff.begin(), stiff.end());
    const double ridge = 1e-8;  // towards the identity: a part no pair reaches stays where it is
    for (double alpha : options.stiffness) {
        for (int round = 0; round < options.iterations; ++round) {
            // Closest points on the head for the vertices that face it.
            const Eigen::MatrixX3d normals = areaWeightedNormals(current, welded.triangles);
            std::vector<Eigen::RowVector3d> target(n);
            std::vector<double> distance(n, std::numeric_limits<double>::infinity());
            std::vector<double> candidates;
            for (int i = 0; i < n; ++i) {
                const Eigen::Vector3d q = (current.row(i) * size + center).transpose();
                int nearest = -1;
                Eigen::Vector3d normal;
                const Eigen::Vector3d p = head.closest(q, &nearest, &normal);
                if (headBoundary[nearest] || normal.dot(normals.row(i).transpose()) < cosLimit) continue;
                target[i] = (p.transpose() - center) / size;
                distance[i] = (target[i] - current.row(i)).norm();
                candidates.push_back(distance[i]);
            }
            if (candidates.size() < 4) return makeError(ErrorCode::InvalidInput, "the template reaches too little of the head to be registered onto it");
            std::nth_element(candidates.begin(), candidates.begin() + candidates.size() / 2, candidates.end());
            const double limit = options.trim * std::max(candidates[candidates.size() / 2], 1e-6);
            // Normal equations of the stiffness, data and landmark terms over the 4n x 3 affine unknowns.
            Eigen::SparseMatrix<double> A = alpha * alpha * stiffness;
            std::vector<Eigen::Triplet<double>> data;
            Eigen::MatrixXd B = Eigen::MatrixXd::Zero(4 * n, 3);
            const auto pull = [&](int i, const Eigen::RowVector3d& to, double weight) {
                const Eigen::Vector4d d(rest(i, 0), rest(i, 1), rest(i, 2), 1.0);
                for (int r = 0; r < 4; ++r) {
                    for (int c = 0; c < 4; ++c) data.emplace_back(4 * i + r, 4 * i + c, weight * d[r] * d[c]);
                    B.row(4 * i + r) += weight * d[r] * to;
                }
            };
            for (int i = 0; i < n; ++i) {
                pulled[i] = distance[i] <= limit;
                if (pulled[i]) pull(i, target[i], 1.0);
                for (int r = 0; r < 4; ++r) data.emplace_back(4 * i + r, 4 * i + r, ridge);
                for (int c = 0; c < 3; ++c) B(4 * i + c, c) += ridge;
            }
            for (const auto& [i, to] : landmarks) pull(i, to, options.landmarkWeight * options.landmarkWeight);
            Eigen::SparseMatrix<double> D(4 * n, 4 * n);
            D.setFromTriplets(data.begin(), data.end());
            A += D;
            auto factor = SparseCholesky::factorise(A);
            if (!factor) return factor.error();
            const Eigen::MatrixXd X = factor->solve(B);
            for (int i = 0; i < n; ++i) current.row(i) = Eigen::RowVector4d(rest(i, 0), rest(i, 1), rest(i, 2), 1.0) * X.middleRows(4 * i, 4);
        }
    }
    Registration result;
    result.vertices.resize(templateMesh.vertexCount(), 3);
    result.distance.resize(templateMesh.vertexCount());
    result.pulled.resize(templateMesh.vertexCount());
    for (int v = 0; v < templateMesh.vertexCount(); ++v) {
        const int p = points.pointOfVertex[v];
        result.vertices.row(v) = current.row(p) * size + center;
        result.distance[v] = (head.closest(result.vertices.row(v).transpose()) - result.vertices.row(v).transpose()).norm();
        result.pulled[v] = pulled[p];
    }
    return result;
}

}  // namespace fd
