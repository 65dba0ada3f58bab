#include <facedrive/geodesics/marching_geodesics.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include <facedrive/runtime/vertex_normals.h>

namespace fd {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Distance at k from known distances di at i and dj at j, in triangle (i, j, k) with
/// edge lengths lij, lik, ljk: the unfolded source S satisfies |S - i| = di, |S - j| = dj
/// and lies across edge ij from k; the straight segment S-k counts only if it crosses ij.
double triangleUpdate(double di, double dj, double lij, double lik, double ljk) {
    double best = std::min(di + lik, dj + ljk);  // through a vertex
    // Layout: i = (0, 0), j = (lij, 0), k above the x axis, S below it.
    const double kx = (lik * lik - ljk * ljk + lij * lij) / (2.0 * lij);
    const double ky2 = lik * lik - kx * kx;
    const double sx = (di * di - dj * dj + lij * lij) / (2.0 * lij);
    const double sy2 = di * di - sx * sx;
    if (ky2 <= 0.0 || sy2 < 0.0) return best;  // circles miss: no straight unfolded path
    const double ky = std::sqrt(ky2), sy = -std::sqrt(sy2);
    // Where the segment S-k crosses y = 0.
    const double x0 = sx + (kx - sx) * (-sy) / (ky - sy);
    if (x0 >= 0.0 && x0 <= lij) best = std::min(best, std::hypot(kx - sx, ky - sy));
    return best;
}

}  // namespace

MarchingGeodesicSolver::MarchingGeodesicSolver(const Mesh& mesh) : m_mesh(mesh) {
    const VertexFaceTable table = buildVertexFaceTable(mesh.triangles, mesh.vertexCount());
    m_faceOffsets = table.offsets;
    m_faces = table.faces;
}

void MarchingGeodesicSolver::distancesFrom(int source, double* d) const {
    std::vector<char> done(static_cast<size_t>(m_mesh.vertexCount()), 0);
    std::fill_n(d, m_mesh.vertexCount(), kInfinity);
    propagate(source, kInfinity, d, done.data());
}

void MarchingGeodesicSolver::distancesWithin(int source, double radius, double* out) const {
    std::vector<char> done(static_cast<size_t>(m_mesh.vertexCount()), 0);
    std::vector<double> d(done.size(), kInfinity);
    propagate(source, radius, d.data(), done.data());
    for (size_t v = 0; v < done.size(); ++v)
        if (done[v]) out[v] = d[v];
}

void MarchingGeodesicSolver::propagate(int source, double radius, double* d, char* done) const {
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> front;
    d[source] = 0.0;
    front.emplace(0.0, source);
    auto length = [&](int a, int b) { return (m_mesh.vertices.row(a) - m_mesh.vertices.row(b)).norm(); };
    while (!front.empty()) {
        const auto [dv, v] = front.top();
        front.pop();
        if (done[v] || dv > d[v]) continue;
        if (dv > radius) break;  // Dijkstra order: every vertex within the radius is final
        done[v] = 1;
        for (int k = m_faceOffsets[v]; k < m_faceOffsets[v + 1]; ++k) {
            const int f = m_faces[k];
            int c = 0;
            while (m_mesh.triangles(f, c) != v) ++c;
            const int a = m_mesh.triangles(f, (c + 1) % 3), b = m_mesh.triangles(f, (c + 2) % 3);
            // Each not-yet-final corner is updated from v and the other corner if final.
            for (const auto& [target, other] : {std::pair{a, b}, std::pair{b, a}}) {
                if (done[target]) continue;
                const double lvt = length(v, target);
                double candidate = d[v] + lvt;
                if (done[other]) candidate = std::min(candidate, triangleUpdate(d[v], d[other], length(v, other), lvt, length(other, target)));
                if (candidate < d[target]) {
                    d[target] = candidate;
                    front.emplace(candidate, target);
                }
            }
        }
    }
}

Eigen::MatrixXd MarchingGeodesicSolver::distances(const std::vector<int>& sources) const {
    Eigen::MatrixXd result(m_mesh.vertexCount(), static_cast<Eigen::Index>(sources.size()));
#pragma omp parallel for schedule(dynamic)
    for (int s = 0; s < static_cast<int>(sources.size()); ++s) distancesFrom(sources[s], result.col(s).data());
    return result;
}

}  // namespace fd
