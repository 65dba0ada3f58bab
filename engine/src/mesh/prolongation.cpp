#include <facedrive/mesh/prolongation.h>

#include <algorithm>
#include <limits>
#include <queue>

#include <facedrive/mesh/surface_query.h>
#include <facedrive/runtime/vertex_normals.h>

namespace fd {
namespace {

/// Per fine vertex, the coarse vertex nearest along the fine mesh's edges (Dijkstra from
/// every coarse vertex at once): it never crosses a hole.
std::vector<int> nearestCoarseAlongSurface(const Mesh& fine, const VertexFaceTable& faces, const SimplifiedMesh& coarse) {
    const int nv = fine.vertexCount();
    std::vector<double> distance(static_cast<size_t>(nv), std::numeric_limits<double>::infinity());
    std::vector<int> owner(static_cast<size_t>(nv), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (size_t c = 0; c < coarse.fineVertex.size(); ++c) {
        const int v = coarse.fineVertex[c];
        distance[v] = 0, owner[v] = static_cast<int>(c), queue.emplace(0.0, v);
    }
    while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > distance[v]) continue;
        for (int k = faces.offsets[v]; k < faces.offsets[v + 1]; ++k)
            for (int corner = 0; corner < 3; ++corner) {
                const int u = fine.triangles(faces.faces[k], corner);
                const double through = d + (fine.vertices.row(u) - fine.vertices.row(v)).norm();
                if (through < distance[u]) distance[u] = through, owner[u] = owner[v], queue.emplace(through, u);
            }
    }
    return owner;
}

/// Barycentric coordinates of p, a point of triangle (a, b, c); the nearest corner's for
/// a triangle without area.
std::array<double, 3> barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d e0 = b - a, e1 = c - a, e2 = p - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = e2.dot(e0), d21 = e2.dot(e1);
    const double denominator = d00 * d11 - d01 * d01;
    if (!(denominator > 1e-300)) {
        const double da = (p - a).squaredNorm(), db = (p - b).squaredNorm(), dc = (p - c).squaredNorm();
        return da <= db && da <= dc ? std::array<double, 3>{1, 0, 0} : db <= dc ? std::array<double, 3>{0, 1, 0} : std::array<double, 3>{0, 0, 1};
    }
    const double wb = std::clamp((d11 * d20 - d01 * d21) / denominator, 0.0, 1.0), wc = std::clamp((d00 * d21 - d01 * d20) / denominator, 0.0, 1.0);
    const double sum = std::max(1.0, wb + wc);
    return {1 - (wb + wc) / sum, wb / sum, wc / sum};
}

}  // namespace

Prolongation::Prolongation(const Mesh& fine, const SimplifiedMesh& coarse) {
    const int nv = fine.vertexCount();
    const VertexFaceTable fineFaces = buildVertexFaceTable(fine.triangles, nv);
    const VertexFaceTable coarseFaces = buildVertexFaceTable(coarse.mesh.triangles, coarse.mesh.vertexCount());
    const std::vector<int> owner = nearestCoarseAlongSurface(fine, fineFaces, coarse);
    m_corner.resize(static_cast<size_t>(nv));
    m_weight.resize(static_cast<size_t>(nv));
    const Mesh& cm = coarse.mesh;
#pragma omp parallel for schedule(dynamic, 1024)
    for (int v = 0; v < nv; ++v) {
        if (coarse.coarseVertex[v] >= 0 || owner[v] < 0) {  // a coarse vertex; or one on no coarse vertex's component (none: checkMesh)
            const int c = std::max(owner[v], 0);
            m_corner[v] = {c, c, c}, m_weight[v] = {1, 0, 0};
            continue;
        }
        // The triangles around the coarse vertices that own v and its neighbours.
        const Eigen::Vector3d q = fine.vertices.row(v);
        double best = std::numeric_limits<double>::infinity();
        int lastOwner = -1;
        for (int k = fineFaces.offsets[v]; k < fineFaces.offsets[v + 1]; ++k)
            for (int corner = 0; corner < 3; ++corner) {
                const int c = owner[fine.triangles(fineFaces.faces[k], corner)];
                if (c < 0 || c == lastOwner) continue;
                lastOwner = c;
                for (int j = coarseFaces.offsets[c]; j < coarseFaces.offsets[c + 1]; ++j) {
                    const int f = coarseFaces.faces[j];
                    const Eigen::Vector3d a = cm.vertices.row(cm.triangles(f, 0)), b = cm.vertices.row(cm.triangles(f, 1)),
                                          d = cm.vertices.row(cm.triangles(f, 2));
                    const Eigen::Vector3d p = closestOnTriangle(q, a, b, d);
                    if (const double gap = (p - q).squaredNorm(); gap < best) {
                        best = gap;
                        m_corner[v] = {cm.triangles(f, 0), cm.triangles(f, 1), cm.triangles(f, 2)};
                        m_weight[v] = barycentric(p, a, b, d);
                    }
                }
            }
        if (!(best < std::numeric_limits<double>::infinity())) m_corner[v] = {owner[v], owner[v], owner[v]}, m_weight[v] = {1, 0, 0};
    }
}

Eigen::MatrixXd Prolongation::apply(const Eigen::MatrixXd& coarseValues) const {
    Eigen::MatrixXd out(fineCount(), coarseValues.cols());
#pragma omp parallel for schedule(static)
    for (int v = 0; v < fineCount(); ++v) {
        const auto& c = m_corner[v];
        const auto& w = m_weight[v];
        out.row(v) = w[0] * coarseValues.row(c[0]) + w[1] * coarseValues.row(c[1]) + w[2] * coarseValues.row(c[2]);
    }
    return out;
}

}  // namespace fd
