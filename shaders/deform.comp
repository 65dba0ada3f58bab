#version 450
// The deform pass of one face: PBW local displacement (eq. 8), multiquadric global
// displacement (eq. 10), their blend (eq. 11), the GRBF baseline, or the screened
// biharmonic interpolant (deform_vertex.glsl); writes rest + displacement into the output.
// The method and the GRBF kernel are specialisation constants, one pipeline each: a branch
// on a push constant around the loops kept llvmpipe from compiling them straight
// (docs/BENCHMARKS.md). So are the vertices per invocation and the workgroup size
// (facedrive/vulkan/dispatch_shape.h chooses both from the device).
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "bindings.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 3) in;
layout(constant_id = 0) const uint VERTICES_PER_INVOCATION = 1;
layout(constant_id = 1) const uint METHOD = FD_METHOD_HYBRID;
layout(constant_id = 2) const uint GRBF_KERNEL = FD_KERNEL_MULTIQUADRIC;
layout(constant_id = 4) const bool COMPACT_BIHARMONIC = false;  // 16-bit slots (facedrive/runtime/rig_tables.h)

vec3 fdRest(uint p) { return vec3(restPositions[3u * p], restPositions[3u * p + 1u], restPositions[3u * p + 2u]); }
int fdPbwFeature(uint i) { return pbwFeature[i]; }
float fdPbwWeight(uint i) { return pbwWeight[i]; }
float fdGrbfDistance(uint i) { return grbfDistance[i]; }
uvec4 fdBiharmonicSlots(uint i) { return biharmonicFeature[i]; }
vec4 fdBiharmonicWeights(uint i) { return biharmonicWeight[i]; }
vec4 fdFrame(uint i) { return frameData[i]; }
vec4 fdCenter(uint j) { return center[j]; }
vec4 fdCoeff(uint j) { return coeff[j]; }
float fdShapeWeight(uint k) { return center[k >> 2u][k & 3u]; }
uint fdBlendBlockStart(uint b) { return blendBlocks[b]; }
uint fdBlendShape(uint e) { return blendShapes[e]; }
float fdBlendDelta(uint i) { return blendDeltas[i]; }
void fdWriteOutput(uint p, vec3 q) {
    const uint o = outIndex(p, pc.outPosition);
    outData[o] = q.x;
    outData[o + 1u] = q.y;
    outData[o + 2u] = q.z;
}
void fdWriteDeformed(uint p, vec4 q) { deformedPositions[p] = q; }
#define fdVertexCount pc.vertexCount
#define fdFeatureCount pc.featureCount
#define fdAlpha pc.alpha
#define fdMethod METHOD
#define fdGrbfKernel GRBF_KERNEL
#define fdCompact COMPACT_BIHARMONIC
#define fdBiharmonicScale pc.biharmonicScale
#define fdWritesNormals (pc.outNormal != FD_NO_NORMALS)
#include "deform_vertex.glsl"

void main() { deformGroup(gl_WorkGroupID.x); }
