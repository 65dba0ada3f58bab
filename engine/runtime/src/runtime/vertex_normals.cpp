#include <facedrive/runtime/vertex_normals.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/simd_clones.h"

namespace fd {

VertexFaceTable buildVertexFaceTable(const Eigen::MatrixX3i& triangles, int vertexCount) {
    VertexFaceTable table;
    table.offsets.assign(static_cast<size_t>(vertexCount) + 1, 0);
    for (int f = 0; f < triangles.rows(); ++f)
        for (int c = 0; c < 3; ++c) ++table.offsets[triangles(f, c) + 1];
    for (int v = 0; v < vertexCount; ++v) table.offsets[v + 1] += table.offsets[v];
    table.faces.resize(static_cast<size_t>(table.offsets.back()));
    std::vector<int> cursor(table.offsets.begin(), table.offsets.end() - 1);
    for (int f = 0; f < triangles.rows(); ++f)
        for (int c = 0; c < 3; ++c) table.faces[cursor[triangles(f, c)]++] = f;
    return table;
}

VertexFanTable buildVertexFanTable(const Eigen::MatrixX3i& triangles, int vertexCount) {
    const VertexFaceTable faces = buildVertexFaceTable(triangles, vertexCount);
    VertexFanTable fans;
    fans.offsets.reserve(static_cast<size_t>(vertexCount) + 1);
    fans.offsets.push_back(0);
    std::vector<std::pair<int, int>> pairs;  // (b, c) of each triangle (v, b, c)
    std::vector<bool> used;
    for (int v = 0; v < vertexCount; ++v) {
        pairs.clear();
        for (int k = faces.offsets[v]; k < faces.offsets[v + 1]; ++k) {
            const int f = faces.faces[k];
            int c = 0;
            while (triangles(f, c) != v) ++c;
            pairs.emplace_back(triangles(f, (c + 1) % 3), triangles(f, (c + 2) % 3));
        }
        used.assign(pairs.size(), false);
        size_t left = pairs.size();
        while (left > 0) {
            // Start an open fan where no pair ends at its first vertex (a boundary), else anywhere.
            size_t start = 0;
            while (used[start]) ++start;
            for (size_t i = 0; i < pairs.size(); ++i) {
                if (used[i]) continue;
                bool continues = false;
                for (size_t j = 0; j < pairs.size(); ++j) continues |= !used[j] && j != i && pairs[j].second == pairs[i].first;
                if (!continues) {
                    start = i;
                    break;
                }
            }
            if (fans.ring.size() > static_cast<size_t>(fans.offsets.back())) fans.ring.push_back(-1);  // a second fan
            fans.ring.push_back(pairs[start].first);
            for (size_t at = start; at != pairs.size();) {
                used[at] = true;
                --left;
                const int next = pairs[at].second;
                fans.ring.push_back(next);
                at = pairs.size();
                for (size_t j = 0; j < pairs.size(); ++j)
                    if (!used[j] && pairs[j].first == next) {
                        at = j;
                        break;
                    }
            }
        }
        fans.offsets.push_back(static_cast<int>(fans.ring.size()));
    }
    return fans;
}

namespace {

/// Four floats in one SIMD register (SSE, NEON, ...): GCC's and Clang's vector extension.
typedef float Float4 __attribute__((vector_size(16)));

/// Vertex r's (x, y, z) in lanes 1 .. 3: the 16 bytes that end with its z, which lie
/// inside the #V x 3 array for every vertex but the first (`firstVertex`: its copy). One
/// unaligned load instead of three, without a packed copy of the positions.
Float4 loadVertex(const float* positions, const Float4& firstVertex, int r) {
    const float* from = r > 0 ? positions + 3 * r - 1 : reinterpret_cast<const float*>(&firstVertex);
    Float4 a;
    std::memcpy(&a, from, sizeof a);
    return a;
}

/// (x, y, z) -> (y, z, x) in lanes 1 .. 3.
Float4 rotated(Float4 a) { return __builtin_shufflevector(a, a, 0, 2, 3, 1); }

}  // namespace

FD_SIMD_CLONES void computeVertexNormalRange(const float* positions, const VertexFanTable& fans, int first, int end, float* normals) {
    // a x b = rotated(a * rotated(b) - rotated(a) * b): the products are summed unrotated
    // and rotated once. A fan separator (-1) reads the vertex itself: a zero edge, so the
    // triangles on either side of it vanish without a branch.
    if (first >= end) return;
    const Float4 firstVertex = {0.f, positions[0], positions[1], positions[2]};
    for (int v = first; v < end; ++v) {
        const Float4 p = loadVertex(positions, firstVertex, v);
        Float4 sum{}, e1{}, r1{};
        for (int k = fans.offsets[v]; k < fans.offsets[v + 1]; ++k) {
            const int r = fans.ring[k];
            const Float4 e2 = loadVertex(positions, firstVertex, r < 0 ? v : r) - p, r2 = rotated(e2);
            sum += e1 * r2 - r1 * e2;
            e1 = e2, r1 = r2;
        }
        const Float4 n = rotated(sum);
        const float len = std::sqrt(n[1] * n[1] + n[2] * n[2] + n[3] * n[3]);
        const float inv = len > 0.f ? 1.f / len : 0.f;
        for (int c = 0; c < 3; ++c) normals[3 * v + c] = n[c + 1] * inv;
    }
}

void computeVertexNormals(const float* positions, const VertexFanTable& fans, int vertexCount, float* normals) {
    const int chunks = (vertexCount + kNormalsChunk - 1) / kNormalsChunk;
#pragma omp parallel for schedule(static)
    for (int c = 0; c < chunks; ++c) computeVertexNormalRange(positions, fans, c * kNormalsChunk, std::min(vertexCount, (c + 1) * kNormalsChunk), normals);
}

}  // namespace fd
