#version 450
// The normals pass of one face (normals_vertex.glsl). Reads the packed positions the
// deform pass wrote; runs after a compute-to-compute barrier.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "bindings.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 0) in;  // the size specialised per device

int fdFanOffset(uint v) { return fanOffsets[v]; }
int fdFanRing(uint k) { return fanRing[k]; }
vec3 fdDeformed(uint v) { return deformedPositions[v].xyz; }
#include "normals_vertex.glsl"

void main() {
    const uint v = gl_GlobalInvocationID.x;
    if (v >= pc.vertexCount || pc.outNormal == FD_NO_NORMALS) return;
    const vec3 n = vertexNormal(v);
    const uint o = outIndex(v, pc.outNormal);
    outData[o] = n.x;
    outData[o + 1u] = n.y;
    outData[o + 2u] = n.z;
}
