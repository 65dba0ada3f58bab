#include <facedrive/mesh/vertex_normals.h>

#include <algorithm>
#include <cmath>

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
                if (!continues) { start = i; break; }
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
                    if (!used[j] && pairs[j].first == next) { at = j; break; }
            }
        }
        fans.offsets.push_back(static_cast<int>(fans.ring.size()));
    }
    return fans;
}

void computeVertexNormalRange(const float* positions, const VertexFanTable& fans, int first, int end, float* normals) {
    for (int v = first; v < end; ++v) {
        const float* P = positions + 3 * v;
        float n[3] = {0.f, 0.f, 0.f};
        int previous = -1;
        float e1[3] = {0.f, 0.f, 0.f};
        for (int k = fans.offsets[v]; k < fans.offsets[v + 1]; ++k) {
            const int r = fans.ring[k];
            if (r < 0) { previous = -1; continue; }
            const float* Q = positions + 3 * r;
            const float e2[3] = {Q[0] - P[0], Q[1] - P[1], Q[2] - P[2]};
            if (previous >= 0) {
                n[0] += e1[1] * e2[2] - e1[2] * e2[1];
                n[1] += e1[2] * e2[0] - e1[0] * e2[2];
                n[2] += e1[0] * e2[1] - e1[1] * e2[0];
            }
            previous = r;
            for (int c = 0; c < 3; ++c) e1[c] = e2[c];
        }
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const float inv = len > 0.f ? 1.f / len : 0.f;
        for (int c = 0; c < 3; ++c) normals[3 * v + c] = n[c] * inv;
    }
}

void computeVertexNormals(const float* positions, const VertexFanTable& fans, int vertexCount, float* normals) {
    constexpr int kChunk = 256;
    const int chunks = (vertexCount + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static)
    for (int c = 0; c < chunks; ++c) computeVertexNormalRange(positions, fans, c * kChunk, std::min(vertexCount, (c + 1) * kChunk), normals);
}

}  // namespace fd
