#version 450
// The normals pass of a batch of faces in one dispatch (normals_vertex.glsl), one vertex
// per lane; faces without normals in their output have no workgroups in it. Only the
// record's fields the pass needs are read: each is a load through an address, once per
// vertex here.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "batch_layout.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 0) in;

uint gFanOffsetBase, gFanRingBase, gVertexBase;

int fdFanOffset(uint v) { return batchFanOffsets[gFanOffsetBase + v]; }
int fdFanRing(uint k) { return batchFanRing[gFanRingBase + k]; }
vec3 fdDeformed(uint v) { return batchDeformed[gVertexBase + v].xyz; }
#include "normals_vertex.glsl"

void main() {
    FaceRecords records = fdRecords();
    const uint face = findFaceIndex(gl_WorkGroupID.x, true);
    const uint v = (gl_WorkGroupID.x - records.face[face].firstNormalsGroup) * gl_WorkGroupSize.x + gl_LocalInvocationID.x;
    if (v >= records.face[face].vertexCount) return;
    gFanOffsetBase = records.face[face].fanOffsetBase;
    gFanRingBase = records.face[face].fanRingBase;
    gVertexBase = records.face[face].vertexBase;
    const vec3 n = vertexNormal(v);
    OutputFloats outputs = OutputFloats(uvec2(records.face[face].address[2 * FD_ADDRESS_OUTPUT], records.face[face].address[2 * FD_ADDRESS_OUTPUT + 1]));
    const uint o = v * records.face[face].outStride + records.face[face].outNormal;
    outputs.v[o] = n.x;
    outputs.v[o + 1u] = n.y;
    outputs.v[o + 2u] = n.z;
}
