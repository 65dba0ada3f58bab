#version 450
// The deform pass of a batch of faces in one dispatch: each workgroup finds its face's
// record and runs deform_vertex.glsl on it. The method is the face's (a workgroup-uniform
// branch), so faces of every method share the dispatch.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "batch_layout.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 3) in;
layout(constant_id = 0) const uint VERTICES_PER_INVOCATION = 1;

Floats gRest, gPbwWeight, gGrbfDistance;
Ints gPbwFeature;
UVec4s gBiharmonicSlots;
Vec4s gBiharmonicWeights, gFrame, gKernel;
OutputFloats gOutput;
DeformedVec4s gDeformed;

vec3 fdRest(uint p) { return vec3(gRest.v[3u * p], gRest.v[3u * p + 1u], gRest.v[3u * p + 2u]); }
int fdPbwFeature(uint i) { return gPbwFeature.v[i]; }
float fdPbwWeight(uint i) { return gPbwWeight.v[i]; }
float fdGrbfDistance(uint i) { return gGrbfDistance.v[i]; }
uvec4 fdBiharmonicSlots(uint i) { return gBiharmonicSlots.v[i]; }
vec4 fdBiharmonicWeights(uint i) { return gBiharmonicWeights.v[i]; }
vec4 fdFrame(uint i) { return gFrame.v[i]; }
vec4 fdCentre(uint j) { return gKernel.v[j]; }
vec4 fdCoeff(uint j) { return gKernel.v[FD_MAX_FEATURES + j]; }
void fdWriteOutput(uint p, vec3 q) {
    const uint o = p * fdFace.outStride + fdFace.outPosition;
    gOutput.v[o] = q.x;
    gOutput.v[o + 1u] = q.y;
    gOutput.v[o + 2u] = q.z;
}
void fdWriteDeformed(uint p, vec4 q) { gDeformed.v[p] = q; }
#define fdVertexCount fdFace.vertexCount
#define fdFeatureCount fdFace.featureCount
#define fdAlpha fdFace.alpha
#define fdMethod fdFace.method
#define fdGrbfKernel fdFace.grbfKernel
#define fdCompact (fdFace.compactBiharmonic != 0u)
#define fdBiharmonicScale fdFace.biharmonicScale
#define fdWritesNormals (fdFace.outNormal != FD_NO_NORMALS)
#include "deform_vertex.glsl"

void main() {
    findFace(gl_WorkGroupID.x, false);
    gRest = Floats(fdAddress(FD_BINDING_REST_POSITIONS));
    gPbwFeature = Ints(fdAddress(FD_BINDING_PBW_FEATURE));
    gPbwWeight = Floats(fdAddress(FD_BINDING_PBW_WEIGHT));
    gGrbfDistance = Floats(fdAddress(FD_BINDING_GRBF_DISTANCE));
    gBiharmonicSlots = UVec4s(fdAddress(FD_BINDING_BIHARMONIC_FEATURE));
    gBiharmonicWeights = Vec4s(fdAddress(FD_BINDING_BIHARMONIC_WEIGHT));
    gFrame = Vec4s(fdAddress(FD_ADDRESS_FRAME));
    gKernel = Vec4s(fdAddress(FD_ADDRESS_KERNEL));
    gOutput = OutputFloats(fdAddress(FD_ADDRESS_OUTPUT));
    gDeformed = DeformedVec4s(fdAddress(FD_ADDRESS_DEFORMED));
    deformGroup(gl_WorkGroupID.x - fdFace.firstDeformGroup);
}
