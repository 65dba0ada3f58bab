#version 450
// Area-weighted unit vertex normals of the deformed mesh: each vertex walks its fans of
// triangles (facedrive/mesh/vertex_normals.h: one neighbour load per triangle), no atomics.
// Reads the packed positions the deform pass wrote; runs after a compute-to-compute barrier.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "bindings.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 0) in;  // the size specialised per device

void main() {
    uint v = gl_GlobalInvocationID.x;
    if (v >= pc.vertexCount || pc.outNormal == FD_NO_NORMALS) return;
    const vec3 P = deformedPositions[v].xyz;
    vec3 n = vec3(0.0);
    vec3 e1 = vec3(0.0);
    bool open = false;
    for (int k = fanOffsets[v]; k < fanOffsets[v + 1u]; ++k) {
        const int r = fanRing[k];
        if (r < 0) { open = false; continue; }  // a second fan starts
        const vec3 e2 = deformedPositions[uint(r)].xyz - P;
        if (open) n += cross(e1, e2);
        e1 = e2;
        open = true;
    }
    float len = length(n);
    n = len > 0.0 ? n / len : vec3(0.0);
    uint o = outIndex(v, pc.outNormal);
    outData[o] = n.x;
    outData[o + 1u] = n.y;
    outData[o + 2u] = n.z;
}
