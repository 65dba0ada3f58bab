#version 450
// Per-vertex deformation of one frame (METHOD.md stages 2a, 2b, 3): PBW local
// displacement (eq. 8), multiquadric global displacement (eq. 10), their blend
// (eq. 11), or the GRBF baseline; writes rest + displacement into the output buffer.
#extension GL_GOOGLE_include_directive : require
#include "shared_layout.h"
#include "bindings.glsl"

layout(local_size_x = FD_WORKGROUP_SIZE) in;

vec3 localDisplacement(uint p, vec3 P) {
    vec3 num = vec3(0.0);
    float den = 0.0;
    uint n = pc.featureCount;
    for (uint k = 0u; k < 3u; ++k) {
        int i = pbwFeature[3u * p + k];
        if (i < 0) break;
        vec4 f = frameData[uint(i)];  // xyz: current position, w: present
        float w = pbwWeight[3u * p + k] * f.w;
        if (w == 0.0) continue;
        vec3 s = frameData[n + uint(i)].xyz;
        vec3 d = P - f.xyz;
        float d2 = dot(d, d);
        if (d2 <= 1e-30) return s;  // the limit d_ip -> 0
        float q = w / d2;
        num += q * s;
        den += q;
    }
    return den == 0.0 ? vec3(0.0) : num / den;
}

vec3 globalDisplacement(vec3 P) {
    vec3 sum = vec3(0.0);
    uint n = pc.featureCount;
    for (uint j = 0u; j < n; ++j) {
        vec4 m = featureRest[j];
        vec3 d = P - m.xyz;
        sum += frameData[2u * n + j].xyz * sqrt(dot(d, d) + m.w);
    }
    return sum;
}

vec3 grbfDisplacement(uint p) {
    vec3 sum = vec3(0.0);
    uint n = pc.featureCount;
    bool inverse = pc.grbfKernel == FD_KERNEL_INVERSE_MULTIQUADRIC;
    for (uint j = 0u; j < n; ++j) {
        float g = grbfDistance[p * n + j];
        float q = sqrt(g * g + grbfRadiusSquared[j]);
        sum += frameData[3u * n + j].xyz * (inverse ? 1.0 / q : q);
    }
    return sum;
}

void main() {
    uint p = gl_GlobalInvocationID.x;
    if (p >= pc.vertexCount) return;
    vec3 P = vec3(restPositions[3u * p], restPositions[3u * p + 1u], restPositions[3u * p + 2u]);
    vec3 s;
    if (pc.method == FD_METHOD_PBW) s = localDisplacement(p, P);
    else if (pc.method == FD_METHOD_RBF) s = globalDisplacement(P);
    else if (pc.method == FD_METHOD_GRBF) s = grbfDisplacement(p);
    else s = pc.alpha * localDisplacement(p, P) + (1.0 - pc.alpha) * globalDisplacement(P);
    vec3 q = P + s;
    uint o = outIndex(p, pc.outPosition);
    outData[o] = q.x;
    outData[o + 1u] = q.y;
    outData[o + 2u] = q.z;
}
