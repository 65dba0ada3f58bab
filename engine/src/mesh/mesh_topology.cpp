#include <facedrive/mesh/mesh_topology.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace fd {
namespace {

std::uint64_t edgeKey(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return (hi << 32) | lo;
}

/// Directed half-edges (from, to) of edges used by exactly one triangle.
std::vector<std::pair<int, int>> boundaryHalfEdges(const Mesh& mesh) {
    std::unordered_map<std::uint64_t, int> faceCount;
    faceCount.reserve(static_cast<size_t>(mesh.triangleCount()) * 3);
    for (int f = 0; f < mesh.triangleCount(); ++f)
        for (int c = 0; c < 3; ++c) ++faceCount[edgeKey(mesh.triangles(f, c), mesh.triangles(f, (c + 1) % 3))];
    std::vector<std::pair<int, int>> result;
    for (int f = 0; f < mesh.triangleCount(); ++f)
        for (int c = 0; c < 3; ++c) {
            const int a = mesh.triangles(f, c), b = mesh.triangles(f, (c + 1) % 3);
            if (faceCount[edgeKey(a, b)] == 1) result.emplace_back(a, b);
        }
    return result;
}

}  // namespace

std::vector<BoundaryLoop> boundaryLoops(const Mesh& mesh) {
    const auto halfEdges = boundaryHalfEdges(mesh);
    std::unordered_multimap<int, size_t> outgoing;
    for (size_t e = 0; e < halfEdges.size(); ++e) outgoing.emplace(halfEdges[e].first, e);
    std::vector<bool> used(halfEdges.size(), false);
    std::vector<BoundaryLoop> loops;
    for (size_t start = 0; start < halfEdges.size(); ++start) {
        if (used[start]) continue;
        BoundaryLoop loop;
        size_t e = start;
        while (!used[e]) {
            used[e] = true;
            const auto [a, b] = halfEdges[e];
            loop.vertices.push_back(a);
            loop.length += (mesh.vertices.row(a) - mesh.vertices.row(b)).norm();
            // Follow an unused boundary edge leaving b (a pinched vertex has several).
            auto range = outgoing.equal_range(b);
            size_t next = e;
            for (auto it = range.first; it != range.second; ++it)
                if (!used[it->second]) {
                    next = it->second;
                    break;
                }
            if (next == e) break;
            e = next;
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

std::vector<bool> boundaryVertices(const Mesh& mesh) {
    std::vector<bool> onBoundary(static_cast<size_t>(mesh.vertexCount()), false);
    for (const auto& [a, b] : boundaryHalfEdges(mesh)) onBoundary[a] = onBoundary[b] = true;
    return onBoundary;
}

int connectedComponents(const Mesh& mesh, std::vector<int>& componentOfVertex) {
    // Union-find over triangle edges.
    std::vector<int> parent(static_cast<size_t>(mesh.vertexCount()));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (int f = 0; f < mesh.triangleCount(); ++f)
        for (int c = 1; c < 3; ++c) parent[find(mesh.triangles(f, c))] = find(mesh.triangles(f, 0));
    componentOfVertex.assign(parent.size(), -1);
    std::unordered_map<int, int> idOfRoot;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        auto [it, inserted] = idOfRoot.emplace(find(v), static_cast<int>(idOfRoot.size()));
        componentOfVertex[v] = it->second;
    }
    return static_cast<int>(idOfRoot.size());
}

double meanEdgeLength(const Mesh& mesh) {
    std::unordered_map<std::uint64_t, double> lengths;
    for (int f = 0; f < mesh.triangleCount(); ++f)
        for (int c = 0; c < 3; ++c) {
            const int a = mesh.triangles(f, c), b = mesh.triangles(f, (c + 1) % 3);
            lengths.emplace(edgeKey(a, b), (mesh.vertices.row(a) - mesh.vertices.row(b)).norm());
        }
    if (lengths.empty()) return 0.0;
    double sum = 0.0;
    for (const auto& [key, length] : lengths) sum += length;
    return sum / static_cast<double>(lengths.size());
}

double boundingBoxDiagonal(const Eigen::MatrixX3d& points) {
    if (points.rows() == 0) return 0.0;
    return (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
}

}  // namespace fd
