#include <facedrive/mesh/mesh_simplification.h>

#include <algorithm>
#include <array>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include <facedrive/mesh/mesh_topology.h>

namespace fd {
namespace {

/// Half-edge collapses in rounds. Each vertex's candidate is its removal into the
/// neighbour that makes the shortest longest new edge; a round takes the cheaper half of
/// the candidates, cheapest first, and skips any whose neighbourhood an earlier collapse of
/// the round changed. So the surviving vertices stay about evenly spaced everywhere, as a
/// solve on the surface wants (quadric simplifiers, meshoptimizer's among them, empty the
/// flat parts, where the screened weights still need resolving: docs/MULTILEVEL.md), and a
/// round costs a sort of the vertices left, with nothing to keep up to date in a queue.
class Collapser {
public:
    Collapser(const Mesh& mesh, const std::vector<int>& keep)
        : m_mesh(mesh), m_alive(static_cast<size_t>(mesh.vertexCount()), true), m_locked(m_alive.size(), false), m_border(boundaryVertices(mesh)),
          m_faces(m_alive.size()), m_living(mesh.vertexCount()) {
        for (int v : keep) m_locked[v] = true;
        m_triangles.resize(static_cast<size_t>(mesh.triangleCount()));
        m_triangleAlive.assign(m_triangles.size(), true);
        for (int t = 0; t < mesh.triangleCount(); ++t)
            for (int k = 0; k < 3; ++k) {
                m_triangles[t][k] = mesh.triangles(t, k);
                m_faces[mesh.triangles(t, k)].push_back(t);
            }
    }

    void collapseTo(int target) {
        std::vector<Candidate> candidates;
        std::vector<bool> changed(m_alive.size(), false);
        while (m_living > target) {
            candidates.clear();
            for (int a = 0; a < static_cast<int>(m_alive.size()); ++a)
                if (m_alive[a] && !m_locked[a]) {
                    neighbours(a, m_aroundA);
                    Candidate best{std::numeric_limits<double>::infinity(), a, -1};
                    for (int b : m_aroundA) best = std::min(best, Candidate{cost(a, b), a, b});
                    if (best.b >= 0) candidates.push_back(best);
                }
            if (candidates.empty()) return;
            const size_t half = std::max<size_t>(1, candidates.size() / 2);
            std::nth_element(candidates.begin(), candidates.begin() + (half - 1), candidates.end());
            candidates.resize(half);
            std::sort(candidates.begin(), candidates.end());
            std::fill(changed.begin(), changed.end(), false);
            int collapsed = 0;
            for (const Candidate& c : candidates) {
                if (m_living <= target) break;
                if (changed[c.a] || changed[c.b] || !tryCollapse(c.a, c.b)) continue;
                ++collapsed;
                changed[c.b] = true;
                for (int u : m_aroundB) changed[u] = true;  // b's neighbours, as tryCollapse left them
            }
            if (collapsed == 0) return;  // nothing left that keeps the surface as it was
        }
    }

    SimplifiedMesh result() const {
        SimplifiedMesh out;
        out.coarseVertex.assign(m_alive.size(), -1);
        for (size_t v = 0; v < m_alive.size(); ++v)
            if (m_alive[v] && !m_faces[v].empty()) out.coarseVertex[v] = static_cast<int>(out.fineVertex.size()), out.fineVertex.push_back(static_cast<int>(v));
        out.mesh.vertices.resize(static_cast<Eigen::Index>(out.fineVertex.size()), 3);
        for (size_t c = 0; c < out.fineVertex.size(); ++c) out.mesh.vertices.row(static_cast<Eigen::Index>(c)) = m_mesh.vertices.row(out.fineVertex[c]);
        std::vector<std::array<int, 3>> kept;
        for (size_t t = 0; t < m_triangles.size(); ++t)
            if (m_triangleAlive[t])
                kept.push_back({out.coarseVertex[m_triangles[t][0]], out.coarseVertex[m_triangles[t][1]], out.coarseVertex[m_triangles[t][2]]});
        out.mesh.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
        for (size_t t = 0; t < kept.size(); ++t)
            for (int k = 0; k < 3; ++k) out.mesh.triangles(static_cast<Eigen::Index>(t), k) = kept[t][k];
        return out;
    }

private:
    /// Removing a into b.
    struct Candidate {
        double cost;  ///< the longest edge the collapse makes, squared
        int a, b;
        bool operator<(const Candidate& o) const { return cost < o.cost || (cost == o.cost && a < o.a); }
    };

    Eigen::Vector3d position(int v) const { return m_mesh.vertices.row(v).transpose(); }
    double cost(int a, int b) const {
        double longest = 0;
        for (int t : m_faces[a])
            for (int u : m_triangles[t]) longest = std::max(longest, (position(u) - position(b)).squaredNorm());
        return longest;
    }
    bool has(int t, int v) const { return m_triangles[t][0] == v || m_triangles[t][1] == v || m_triangles[t][2] == v; }

    void neighbours(int v, std::vector<int>& out) const {
        out.clear();
        for (int t : m_faces[v])
            for (int u : m_triangles[t])
                if (u != v && std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
    }

    /// Whether the border turns by less than 25 degrees at border vertex a: removing a
    /// moves the border by little (a hole's shape, a mesh's corners stay).
    bool straightBorder(int a) {
        neighbours(a, m_aroundA);
        std::vector<int> along;
        for (int u : m_aroundA) {
            int shared = 0;
            for (int t : m_faces[a]) shared += has(t, u);
            if (shared == 1) along.push_back(u);
        }
        if (along.size() != 2) return false;
        const Eigen::Vector3d in = position(a) - position(along[0]), out = position(along[1]) - position(a);
        return in.dot(out) >= std::cos(25 * 3.14159265358979 / 180) * in.norm() * out.norm();
    }

    /// Removes `a`, its triangles taking `b` instead, where that keeps the surface as it
    /// was: a manifold with the same holes and no triangle turned over or flattened.
    bool tryCollapse(int a, int b) {
        if (m_locked[a]) return false;
        int shared = 0;  // triangles on the edge
        for (int t : m_faces[a]) shared += has(t, b);
        if (shared == 0) return false;                                         // no longer an edge
        if (m_border[a] && (shared != 1 || !straightBorder(a))) return false;  // along its border only, and not at a corner
        // The link condition: a and b have no neighbours in common but the edge's opposite corners.
        neighbours(a, m_aroundA);
        neighbours(b, m_aroundB);
        int common = 0;
        for (int u : m_aroundA) common += std::find(m_aroundB.begin(), m_aroundB.end(), u) != m_aroundB.end();
        if (common != shared) return false;
        if (m_border[a] && m_border[b] && m_aroundA.size() <= 2) return false;  // the last triangle of a strip
        for (int t : m_faces[a]) {
            if (has(t, b)) continue;
            std::array<int, 3> moved = m_triangles[t];
            for (int& v : moved)
                if (v == a) v = b;
            const Eigen::Vector3d before = triangleNormal(m_triangles[t]), after = triangleNormal(moved);
            if (after.dot(before) < 0.5 * after.norm() * before.norm()) return false;   // turned more than 60 degrees
            if (quality(moved) < std::min(0.1, quality(m_triangles[t]))) return false;  // a sliver where there was none
        }
        const std::vector<int> around = std::move(m_faces[a]);
        for (int t : around) {
            if (has(t, b)) {
                m_triangleAlive[t] = false;
                for (int v : m_triangles[t])
                    if (v != a) std::erase(m_faces[v], t);
                continue;
            }
            for (int& v : m_triangles[t])
                if (v == a) v = b;
            m_faces[b].push_back(t);
        }
        m_faces[a].clear();
        m_alive[a] = false;
        --m_living;
        neighbours(b, m_aroundB);
        return true;
    }

    /// Twice the area over the longest edge squared: sqrt(3)/2 for an equilateral triangle, 0 for a line.
    double quality(const std::array<int, 3>& t) const {
        const double longest = std::max({(position(t[0]) - position(t[1])).squaredNorm(), (position(t[1]) - position(t[2])).squaredNorm(),
                                         (position(t[2]) - position(t[0])).squaredNorm()});
        return triangleNormal(t).norm() / longest;
    }

    /// Twice the area times the unit normal.
    Eigen::Vector3d triangleNormal(const std::array<int, 3>& t) const { return (position(t[1]) - position(t[0])).cross(position(t[2]) - position(t[0])); }

    const Mesh& m_mesh;
    std::vector<bool> m_alive, m_locked, m_border;
    std::vector<std::array<int, 3>> m_triangles;
    std::vector<bool> m_triangleAlive;
    std::vector<std::vector<int>> m_faces;  // per vertex, its living triangles
    int m_living;
    std::vector<int> m_aroundA, m_aroundB;
};

}  // namespace

Result<SimplifiedMesh> simplifyMesh(const Mesh& fine, int targetVertices, const std::vector<int>& keep) {
    for (int v : keep)
        if (v < 0 || v >= fine.vertexCount())
            return makeError(ErrorCode::InvalidInput, "mesh simplification: kept vertex " + std::to_string(v) + " is out of range");
    Collapser collapser(fine, keep);
    collapser.collapseTo(targetVertices);
    SimplifiedMesh out = collapser.result();
    for (int v : keep)
        if (out.coarseVertex[v] < 0) return makeError(ErrorCode::Singular, "mesh simplification: kept vertex " + std::to_string(v) + " was lost");
    return out;
}

}  // namespace fd
