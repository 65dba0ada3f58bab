#version 450
// Per-vertex deformation of one frame (docs/METHOD.md stages 2a, 2b, 3): PBW local
// displacement (eq. 8), multiquadric global displacement (eq. 10), their blend
// (eq. 11), the GRBF baseline, or the screened biharmonic interpolant; writes rest + displacement into the output buffer.
//
// Each invocation handles VERTICES_PER_INVOCATION vertices (a specialisation constant),
// a workgroup apart, so that at every step neighbouring lanes read neighbouring
// vertices: 1 on GPUs; 8 on CPU drivers, where each feature's centre and coefficients
// are then loaded once for 8 vertices instead of once per vertex. The workgroup size is
// specialised too (facedrive/vulkan/dispatch_shape.h chooses both from the device). The method and the
// GRBF kernel are specialisation constants too, one pipeline each: a branch on a push
// constant around the loops kept llvmpipe from compiling them straight (docs/BENCHMARKS.md).
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "bindings.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE, local_size_x_id = 3) in;
layout(constant_id = 0) const uint VERTICES_PER_INVOCATION = 1;
layout(constant_id = 1) const uint METHOD = FD_METHOD_HYBRID;
layout(constant_id = 2) const uint GRBF_KERNEL = FD_KERNEL_MULTIQUADRIC;
layout(constant_id = 4) const bool COMPACT_BIHARMONIC = false;  // 16-bit slots (facedrive/deform/rig_tables.h)

// Eq. 8, branch-free as in the CPU evaluator: an unused slot (-1) reads feature 0 with
// weight 0, and a vertex on its feature (d -> 0) gets q = w / 1e-30, which outweighs the
// others: the limit, that feature's displacement.
vec3 localDisplacement(uint p, vec3 P) {
    vec3 num = vec3(0.0);
    float den = 0.0;
    for (uint k = 0u; k < 3u; ++k) {
        const int raw = pbwFeature[3u * p + k];
        const uint i = uint(max(raw, 0));
        const vec4 f = frameData[i];  // xyz: current position, w: present
        const float w = pbwWeight[3u * p + k] * f.w * float(raw >= 0);
        const vec3 d = P - f.xyz;
        const float q = w / max(dot(d, d), 1e-30);
        num += q * frameData[pc.featureCount + i].xyz;
        den += q;
    }
    return num * (float(den > 0.0) / max(den, 1e-30));
}

// Read four slots per load: llvmpipe loads storage buffers lane by lane, so fewer and
// wider loads are what makes this pass cheaper there (and on GPUs, 16-byte loads).
// Compact slots hold the feature in the low 16 bits and the weight's steps, signed, in the
// high 16: half the bytes per vertex.
vec3 biharmonicDisplacement(uint p) {
    vec3 sum = vec3(0.0);
    for (uint k = 0u; k < FD_BIHARMONIC_WEIGHTS / 4u; ++k) {
        const uvec4 slots = biharmonicFeature[p * (FD_BIHARMONIC_WEIGHTS / 4u) + k];
        const vec4 w = COMPACT_BIHARMONIC ? vec4(ivec4(slots) >> 16) * pc.biharmonicScale : biharmonicWeight[p * (FD_BIHARMONIC_WEIGHTS / 4u) + k];
        const ivec4 f = ivec4(COMPACT_BIHARMONIC ? slots & 0xFFFFu : slots) + int(pc.featureCount);
        sum += w.x * frameData[f.x].xyz + w.y * frameData[f.y].xyz + w.z * frameData[f.z].xyz + w.w * frameData[f.w].xyz;
    }
    return sum;
}

uint vertexOf(uint v) {
    return gl_WorkGroupID.x * (gl_WorkGroupSize.x * VERTICES_PER_INVOCATION) + v * gl_WorkGroupSize.x + gl_LocalInvocationID.x;
}

void main() {
    vec3 P[VERTICES_PER_INVOCATION];
    vec3 sum[VERTICES_PER_INVOCATION];
    for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
        const uint p = min(vertexOf(v), pc.vertexCount - 1u);  // past the end: a repeat, never stored
        P[v] = vec3(restPositions[3u * p], restPositions[3u * p + 1u], restPositions[3u * p + 2u]);
        sum[v] = vec3(0.0);
    }
    const uint n = pc.featureCount;
    if (METHOD == FD_METHOD_GRBF) {
        const bool inverse = GRBF_KERNEL == FD_KERNEL_INVERSE_MULTIQUADRIC;
        for (uint j = 0u; j < n; ++j) {
            const float r2 = centre[j].w;
            const vec3 c = coeff[j].xyz;
            for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
                const float g = grbfDistance[min(vertexOf(v), pc.vertexCount - 1u) * n + j];
                const float q = sqrt(g * g + r2);
                sum[v] += c * (inverse ? 1.0 / q : q);
            }
        }
    } else if (METHOD == FD_METHOD_HYBRID || METHOD == FD_METHOD_RBF) {
        // sum_j c_j sqrt(|P - m_j|^2 + r_j^2), unrolled by two features.
        uint j = 0u;
        for (; j + 1u < n; j += 2u) {
            const vec4 m0 = centre[j], m1 = centre[j + 1u];
            const vec3 c0 = coeff[j].xyz, c1 = coeff[j + 1u].xyz;
            for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
                const vec3 d0 = P[v] - m0.xyz, d1 = P[v] - m1.xyz;
                sum[v] += c0 * sqrt(dot(d0, d0) + m0.w) + c1 * sqrt(dot(d1, d1) + m1.w);
            }
        }
        if (j < n) {
            const vec4 m0 = centre[j];
            const vec3 c0 = coeff[j].xyz;
            for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
                const vec3 d0 = P[v] - m0.xyz;
                sum[v] += c0 * sqrt(dot(d0, d0) + m0.w);
            }
        }
    }
    for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
        const uint p = vertexOf(v);
        if (p >= pc.vertexCount) break;
        vec3 s = sum[v];
        if (METHOD == FD_METHOD_PBW) s = localDisplacement(p, P[v]);
        else if (METHOD == FD_METHOD_BIHARMONIC) s = biharmonicDisplacement(p);
        else if (METHOD == FD_METHOD_HYBRID) s = pc.alpha * localDisplacement(p, P[v]) + (1.0 - pc.alpha) * s;
        const vec3 q = P[v] + s;
        const uint o = outIndex(p, pc.outPosition);
        outData[o] = q.x;
        outData[o + 1u] = q.y;
        outData[o + 2u] = q.z;
        if (pc.outNormal != FD_NO_NORMALS) deformedPositions[p] = vec4(q, 0.0);
    }
}
