#version 450
// The normals pass of a batch of faces in one dispatch (normals_vertex.glsl); faces
// without normals in their output have no workgroups in it. Each invocation walks
// VERTICES_PER_INVOCATION vertices a workgroup apart, as the deform pass does, so that
// finding the face and its addresses is paid once for several vertices.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "batch_layout.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 0) in;
layout(constant_id = 1) const uint VERTICES_PER_INVOCATION = 1;

Ints gFanOffsets, gFanRing;
DeformedVec4s gDeformed;

int fdFanOffset(uint v) { return gFanOffsets.v[v]; }
int fdFanRing(uint k) { return gFanRing.v[k]; }
vec3 fdDeformed(uint v) { return gDeformed.v[v].xyz; }
#include "normals_vertex.glsl"

void main() {
    findFace(gl_WorkGroupID.x, true);
    gFanOffsets = Ints(fdAddress(FD_BINDING_FAN_OFFSETS));
    gFanRing = Ints(fdAddress(FD_BINDING_FAN_RING));
    gDeformed = DeformedVec4s(fdAddress(FD_ADDRESS_DEFORMED));
    OutputFloats outputs = OutputFloats(fdAddress(FD_ADDRESS_OUTPUT));
    const uint first = (gl_WorkGroupID.x - fdFace.firstNormalsGroup) * (gl_WorkGroupSize.x * VERTICES_PER_INVOCATION) + gl_LocalInvocationID.x;
    for (uint k = 0u; k < VERTICES_PER_INVOCATION; ++k) {
        const uint v = first + k * gl_WorkGroupSize.x;
        if (v >= fdFace.vertexCount) break;
        const vec3 n = vertexNormal(v);
        const uint o = v * fdFace.outStride + fdFace.outNormal;
        outputs.v[o] = n.x;
        outputs.v[o + 1u] = n.y;
        outputs.v[o + 2u] = n.z;
    }
}
