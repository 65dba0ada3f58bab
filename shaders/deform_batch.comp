#version 450
// The deform pass of a batch of faces in one dispatch: each workgroup finds its face's
// record and runs deform_vertex.glsl on it. The method, GRBF kernel and biharmonic table
// format are specialised as in deform.comp: a runtime branch on the face's method, though
// uniform in each workgroup, made llvmpipe's frame 1.5 - 1.8x slower (docs/BENCHMARKS.md),
// so a batch records one dispatch per method its faces use.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "batch_layout.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 3) in;
layout(constant_id = 0) const uint VERTICES_PER_INVOCATION = 1;
layout(constant_id = 1) const uint METHOD = FD_METHOD_HYBRID;
layout(constant_id = 2) const uint GRBF_KERNEL = FD_KERNEL_MULTIQUADRIC;
layout(constant_id = 4) const bool COMPACT_BIHARMONIC = false;

FdFaceRecord fdFace;  // this workgroup's face, read once for VERTICES_PER_INVOCATION vertices per lane

uvec2 fdAddress(uint which) { return uvec2(fdFace.address[2u * which], fdFace.address[2u * which + 1u]); }

Floats gRest, gPbwWeight, gGrbfDistance, gBlendDeltas;
Ints gPbwFeature;
UInts gBlendBlocks, gBlendShapes;
UVec4s gBiharmonicSlots;
Vec4s gBiharmonicWeights, gFrame, gKernel;
OutputFloats gOutput;

vec3 fdRest(uint p) { return vec3(gRest.v[3u * p], gRest.v[3u * p + 1u], gRest.v[3u * p + 2u]); }
int fdPbwFeature(uint i) { return gPbwFeature.v[i]; }
float fdPbwWeight(uint i) { return gPbwWeight.v[i]; }
float fdGrbfDistance(uint i) { return gGrbfDistance.v[i]; }
uvec4 fdBiharmonicSlots(uint i) { return gBiharmonicSlots.v[i]; }
vec4 fdBiharmonicWeights(uint i) { return gBiharmonicWeights.v[i]; }
// The face's frame block (gathered at each vertex's features by PBW and the biharmonic
// sum) and kernel block (read by every lane at once in the RBF sums): copied into shared
// memory once per workgroup, because llvmpipe loads through an address lane by lane.
shared vec4 sFrame[2 * FD_MAX_FEATURES];
shared vec4 sKernel[2 * FD_MAX_FEATURES];
vec4 fdFrame(uint i) { return sFrame[i]; }
vec4 fdCenter(uint j) { return sKernel[j]; }
vec4 fdCoeff(uint j) { return sKernel[FD_MAX_FEATURES + j]; }
float fdShapeWeight(uint k) { return sKernel[k >> 2u][k & 3u]; }
uint fdBlendBlockStart(uint b) { return gBlendBlocks.v[b]; }
uint fdBlendShape(uint e) { return gBlendShapes.v[e]; }
float fdBlendDelta(uint i) { return gBlendDeltas.v[i]; }
void fdWriteOutput(uint p, vec3 q) {
    const uint o = p * fdFace.outStride + fdFace.outPosition;
    gOutput.v[o] = q.x;
    gOutput.v[o + 1u] = q.y;
    gOutput.v[o + 2u] = q.z;
}
void fdWriteDeformed(uint p, vec4 q) { batchDeformed[fdFace.vertexBase + p] = q; }
#define fdVertexCount fdFace.vertexCount
#define fdFeatureCount fdFace.featureCount
#define fdAlpha fdFace.alpha
#define fdMethod METHOD
#define fdGrbfKernel GRBF_KERNEL
#define fdCompact COMPACT_BIHARMONIC
#define fdBiharmonicScale fdFace.biharmonicScale
#define fdWritesNormals (fdFace.outNormal != FD_NO_NORMALS)
#include "deform_vertex.glsl"

void main() {
    fdFace = fdRecords().face[findFaceIndex(gl_WorkGroupID.x, false)];
    gRest = Floats(fdAddress(FD_BINDING_REST_POSITIONS));
    gPbwFeature = Ints(fdAddress(FD_BINDING_PBW_FEATURE));
    gPbwWeight = Floats(fdAddress(FD_BINDING_PBW_WEIGHT));
    gGrbfDistance = Floats(fdAddress(FD_BINDING_GRBF_DISTANCE));
    gBiharmonicSlots = UVec4s(fdAddress(FD_BINDING_BIHARMONIC_FEATURE));
    gBiharmonicWeights = Vec4s(fdAddress(FD_BINDING_BIHARMONIC_WEIGHT));
    gBlendBlocks = UInts(fdAddress(FD_BINDING_BLEND_BLOCKS));
    gBlendShapes = UInts(fdAddress(FD_BINDING_BLEND_SHAPES));
    gBlendDeltas = Floats(fdAddress(FD_BINDING_BLEND_DELTAS));
    gFrame = Vec4s(fdAddress(FD_ADDRESS_FRAME));
    gKernel = Vec4s(fdAddress(FD_ADDRESS_KERNEL));
    gOutput = OutputFloats(fdAddress(FD_ADDRESS_OUTPUT));
    const uint n = fdFace.featureCount;
    if (METHOD == FD_METHOD_HYBRID || METHOD == FD_METHOD_PBW || METHOD == FD_METHOD_BIHARMONIC || METHOD == FD_METHOD_BLENDSHAPES)
        for (uint i = gl_LocalInvocationID.x; i < 2u * n; i += gl_WorkGroupSize.x) sFrame[i] = gFrame.v[i];
    if (METHOD == FD_METHOD_BLENDSHAPES || METHOD == FD_METHOD_BLENDSHAPES_ONLY)  // the weights, four to an entry
        for (uint i = gl_LocalInvocationID.x; i < (fdFace.shapeCount + 3u) / 4u; i += gl_WorkGroupSize.x) sKernel[i] = gKernel.v[i];
    if (METHOD == FD_METHOD_HYBRID || METHOD == FD_METHOD_RBF || METHOD == FD_METHOD_GRBF)
        for (uint i = gl_LocalInvocationID.x; i < 2u * n; i += gl_WorkGroupSize.x) {
            const uint at = i < n ? i : FD_MAX_FEATURES + i - n;  // centres, then coefficients
            sKernel[at] = gKernel.v[at];
        }
    barrier();
    deformGroup(gl_WorkGroupID.x - fdFace.firstDeformGroup);
}
