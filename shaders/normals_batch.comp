#version 450
// The normals pass of a batch of faces in one dispatch (normals_vertex.glsl); faces
// without normals in their output have no workgroups in it.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "batch_layout.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 0) in;

Ints gFanOffsets, gFanRing;
DeformedVec4s gDeformed;

int fdFanOffset(uint v) { return gFanOffsets.v[v]; }
int fdFanRing(uint k) { return gFanRing.v[k]; }
vec3 fdDeformed(uint v) { return gDeformed.v[v].xyz; }
#include "normals_vertex.glsl"

void main() {
    findFace(gl_WorkGroupID.x, true);
    const uint v = (gl_WorkGroupID.x - fdFace.firstNormalsGroup) * gl_WorkGroupSize.x + gl_LocalInvocationID.x;
    if (v >= fdFace.vertexCount || fdFace.outNormal == FD_NO_NORMALS) return;
    gFanOffsets = Ints(fdAddress(FD_BINDING_FAN_OFFSETS));
    gFanRing = Ints(fdAddress(FD_BINDING_FAN_RING));
    gDeformed = DeformedVec4s(fdAddress(FD_ADDRESS_DEFORMED));
    const vec3 n = vertexNormal(v);
    OutputFloats out_ = OutputFloats(fdAddress(FD_ADDRESS_OUTPUT));
    const uint o = v * fdFace.outStride + fdFace.outNormal;
    out_.v[o] = n.x;
    out_.v[o + 1u] = n.y;
    out_.v[o + 2u] = n.z;
}
