#version 450
// Area-weighted unit vertex normals of the deformed mesh: each vertex gathers the
// area-normals of its triangles (a precomputed vertex-to-face table), no atomics.
// Reads the positions the deform pass wrote; runs after a compute-to-compute barrier.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "bindings.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE) in;

vec3 deformed(int v) {
    uint o = outIndex(uint(v), pc.outPosition);
    return vec3(outData[o], outData[o + 1u], outData[o + 2u]);
}

void main() {
    uint v = gl_GlobalInvocationID.x;
    if (v >= pc.vertexCount || pc.outNormal == FD_NO_NORMALS) return;
    vec3 n = vec3(0.0);
    for (int k = vertexFaceOffsets[v]; k < vertexFaceOffsets[v + 1u]; ++k) {
        int f = vertexFaces[k];
        vec3 a = deformed(triangles[3 * f]);
        vec3 b = deformed(triangles[3 * f + 1]);
        vec3 c = deformed(triangles[3 * f + 2]);
        n += cross(b - a, c - a);
    }
    float len = length(n);
    n = len > 0.0 ? n / len : vec3(0.0);
    uint o = outIndex(v, pc.outNormal);
    outData[o] = n.x;
    outData[o + 1u] = n.y;
    outData[o + 2u] = n.z;
}
