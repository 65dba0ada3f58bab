#include "engine/vertex_normals.h"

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

void computeVertexNormals(const float* positions, const int* triangles, const VertexFaceTable& table, int vertexCount,
                          float* normals) {
#pragma omp parallel for schedule(static)
    for (int v = 0; v < vertexCount; ++v) {
        float n[3] = {0.f, 0.f, 0.f};
        for (int k = table.offsets[v]; k < table.offsets[v + 1]; ++k) {
            const int* t = triangles + 3 * table.faces[k];
            const float* a = positions + 3 * t[0];
            const float* b = positions + 3 * t[1];
            const float* c = positions + 3 * t[2];
            const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            const float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            n[0] += e1[1] * e2[2] - e1[2] * e2[1];
            n[1] += e1[2] * e2[0] - e1[0] * e2[2];
            n[2] += e1[0] * e2[1] - e1[1] * e2[0];
        }
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const float inv = len > 0.f ? 1.f / len : 0.f;
        for (int c = 0; c < 3; ++c) normals[3 * v + c] = n[c] * inv;
    }
}

}  // namespace fd
