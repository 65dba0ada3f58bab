#include <facedrive/capture/rig_fitting.h>

#include <facedrive/mesh/vertex_normals.h>

#include <algorithm>
#include <limits>
#include <map>

namespace fd {
namespace {

/// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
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

int nearestVertex(const Mesh& mesh, const Eigen::RowVector3d& p, double* distance = nullptr) {
    Eigen::Index best;
    const double d2 = (mesh.vertices.rowwise() - p).rowwise().squaredNorm().minCoeff(&best);
    if (distance) *distance = std::sqrt(d2);
    return static_cast<int>(best);
}

}  // namespace

Result<RigFit> fitMarkersToMesh(const Mesh& mesh, const MarkerSet& capture, const RigFitOptions& options, const std::string& captureName) {
    if (options.frame < 0 || options.frame >= capture.frameCount())
        return makeError(ErrorCode::InvalidInput, captureName + ": frame " + std::to_string(options.frame) + " out of range");
    std::vector<int> markers;
    for (int m = 0; m < capture.markerCount(); ++m)
        if (!capture.missing(options.frame, m)) markers.push_back(m);
    if (markers.size() < 3) return makeError(ErrorCode::InvalidInput, captureName + ": fewer than 3 markers in frame " + std::to_string(options.frame));
    Eigen::MatrixX3d cloud(static_cast<Eigen::Index>(markers.size()), 3);
    for (size_t i = 0; i < markers.size(); ++i) cloud.row(i) = options.unitScale * capture.positions.block<1, 3>(options.frame, 3 * markers[i]);

    SimilarityTransform T;
    if (!options.landmarks.empty()) {
        if (options.landmarks.size() < 3) return makeError(ErrorCode::InvalidInput, "--landmarks: at least 3 label:vertex pairs are needed");
        Eigen::MatrixX3d from(static_cast<Eigen::Index>(options.landmarks.size()), 3), to(from.rows(), 3);
        for (size_t k = 0; k < options.landmarks.size(); ++k) {
            const auto& [label, vertex] = options.landmarks[k];
            const int m = capture.markerIndex(label);
            if (m < 0 || capture.missing(options.frame, m)) return makeError(ErrorCode::InvalidInput, "--landmarks: no marker '" + label + "' in frame " + std::to_string(options.frame));
            if (vertex < 0 || vertex >= mesh.vertexCount()) return makeError(ErrorCode::InvalidInput, "--landmarks: vertex " + std::to_string(vertex) + " out of range");
            from.row(k) = options.unitScale * capture.positions.block<1, 3>(options.frame, 3 * m);
            to.row(k) = mesh.vertices.row(vertex);
        }
        auto initial = umeyama(from, to);
        if (!initial) return makeError(initial.error().code, "--landmarks: " + initial.error().message);
        T = *initial;
    } else {
        // Shared axes and units: the frontmost marker (largest z, the nose) on the
        // frontmost vertex, then a rigid closest-point refinement.
        Eigen::Index frontMarker, frontVertex;
        cloud.col(2).maxCoeff(&frontMarker);
        mesh.vertices.col(2).maxCoeff(&frontVertex);
        T.translation = (mesh.vertices.row(frontVertex) - cloud.row(frontMarker)).transpose();
    }
    // Closest-point refinement of the similarity (ICP); a marker's partner is its
    // nearest vertex under the current transform.
    // Partners are closest surface points (searched on the triangles around the nearest
    // vertex), so that markers can settle between vertices instead of snapping early.
    const VertexFaceTable faces = buildVertexFaceTable(mesh.triangles, mesh.vertexCount());
    auto closestOnSurface = [&](const Eigen::RowVector3d& q) {
        const int v = nearestVertex(mesh, q);
        Eigen::Vector3d best = mesh.vertices.row(v);
        for (int k = faces.offsets[v]; k < faces.offsets[v + 1]; ++k) {
            const int f = faces.faces[k];
            const Eigen::Vector3d c = closestOnTriangle(q.transpose(), mesh.vertices.row(mesh.triangles(f, 0)), mesh.vertices.row(mesh.triangles(f, 1)),
                                                        mesh.vertices.row(mesh.triangles(f, 2)));
            if ((c - q.transpose()).squaredNorm() < (best - q.transpose()).squaredNorm()) best = c;
        }
        return Eigen::RowVector3d(best.transpose());
    };
    for (int it = 0; it < options.iterations; ++it) {
        Eigen::MatrixX3d partners(cloud.rows(), 3);
        for (Eigen::Index i = 0; i < cloud.rows(); ++i) partners.row(i) = closestOnSurface(T.apply(cloud.row(i)));
        // Without landmarks the scale is the units' (a point-to-surface fit cannot tell an
        // 8% larger actor from markers sliding outwards); with them it is refined too.
        Result<SimilarityTransform> next = options.landmarks.empty() ? [&]() -> Result<SimilarityTransform> {
            auto rigid = kabsch(cloud, partners);
            if (!rigid) return rigid.error();
            return SimilarityTransform{1.0, rigid->rotation, rigid->translation};
        }() : umeyama(cloud, partners);
        if (!next) break;
        const double change = (next->translation - T.translation).norm() + (next->rotation - T.rotation).norm() + std::abs(next->scale - T.scale);
        T = *next;
        if (change < 1e-10) break;
    }
    RigFit fit;
    fit.transform = T;
    std::map<int, std::string> onVertex;
    for (Eigen::Index i = 0; i < cloud.rows(); ++i) {
        double residual = 0;
        const int v = nearestVertex(mesh, T.apply(cloud.row(i)), &residual);
        const std::string& label = capture.labels[markers[i]];
        if (auto [it, inserted] = onVertex.emplace(v, label); !inserted)
            return makeError(ErrorCode::InvalidInput, captureName + ": markers '" + it->second + "' and '" + label + "' both land on vertex " + std::to_string(v) +
                                                          " (the mesh is too coarse there, or the alignment failed: give --landmarks)");
        fit.features.push_back({label, v});
        fit.residuals.push_back(residual);
    }
    return fit;
}

}  // namespace fd
