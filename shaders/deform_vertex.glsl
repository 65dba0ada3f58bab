// The deform pass's per-vertex arithmetic (docs/METHOD.md stages 2a, 2b, 3), shared by
// the one-face entry point (deform.comp: descriptors, everything specialised) and the
// batch one (deform_batch.comp: buffer addresses, the face's values read per workgroup).
// The includer defines the accessors fdRest, fdPbwFeature, fdPbwWeight, fdGrbfDistance,
// fdBiharmonicSlots, fdBiharmonicWeights, fdFrame, fdCenter, fdCoeff, fdShapeWeight,
// fdBlendBlockStart, fdBlendShape, fdBlendDelta, fdWriteOutput and fdWriteDeformed, and
// the values fdVertexCount, fdFeatureCount, fdAlpha, fdMethod, fdGrbfKernel, fdCompact,
// fdBiharmonicScale and fdWritesNormals.
//
// Each invocation handles VERTICES_PER_INVOCATION vertices, a workgroup apart, so that at
// every step neighbouring lanes read neighbouring vertices: 1 on GPUs; 8 on CPU drivers,
// where each feature's centre and coefficients are then loaded once for 8 vertices.

// Eq. 8, branch-free as in the CPU evaluator: an unused slot (-1) reads feature 0 with
// weight 0, and a vertex on its feature (d -> 0) gets q = w / 1e-30, which outweighs the
// others: the limit, that feature's displacement.
vec3 localDisplacement(uint p, vec3 P) {
    precise vec3 num = vec3(0.0);
    precise float den = 0.0;
    for (uint k = 0u; k < 3u; ++k) {
        const int raw = fdPbwFeature(3u * p + k);
        const uint i = uint(max(raw, 0));
        const vec4 f = fdFrame(i);  // xyz: current position, w: present
        const float w = fdPbwWeight(3u * p + k) * f.w * float(raw >= 0);
        precise const vec3 d = P - f.xyz;
        precise const float q = w / max(d.x * d.x + d.y * d.y + d.z * d.z, 1e-30);
        num += q * fdFrame(fdFeatureCount + i).xyz;
        den += q;
    }
    return num * (float(den > 0.0) / max(den, 1e-30));
}

// Four slots per load: llvmpipe loads storage buffers lane by lane, so fewer and wider
// loads are what makes this pass cheaper there (and on GPUs, 16-byte loads). Compact
// slots hold the feature in the low 16 bits and the weight's steps, signed, in the high 16.
vec3 biharmonicDisplacement(uint p) {
    precise vec3 sum = vec3(0.0);
    for (uint k = 0u; k < FD_BIHARMONIC_WEIGHTS / 4u; ++k) {
        const uint at = p * (FD_BIHARMONIC_WEIGHTS / 4u) + k;
        const uvec4 slots = fdBiharmonicSlots(at);
        const vec4 w = fdCompact ? vec4(ivec4(slots) >> 16) * fdBiharmonicScale : fdBiharmonicWeights(at);
        const ivec4 f = ivec4(fdCompact ? slots & 0xFFFFu : slots) + int(fdFeatureCount);
        sum += w.x * fdFrame(f.x).xyz;
        sum += w.y * fdFrame(f.y).xyz;
        sum += w.z * fdFrame(f.z).xyz;
        sum += w.w * fdFrame(f.w).xyz;
    }
    return sum;
}

// The blendshapes' blend (facedrive/runtime/rig_tables.h, BlendshapeTable): the entries of
// the vertex's block, each shape at weight 0 skipped. The lanes of a workgroup share a
// block (a workgroup step is FD_BLENDSHAPE_BLOCK vertices where the workgroup size is), so
// the loop and the skip are uniform and the deltas' loads contiguous.
vec3 blendDisplacement(uint p) {
    const uint block = p / FD_BLENDSHAPE_BLOCK, lane = p % FD_BLENDSHAPE_BLOCK;
    const uint end = fdBlendBlockStart(block + 1u);
    precise vec3 sum = vec3(0.0);
    for (uint e = fdBlendBlockStart(block); e < end; ++e) {
        const float w = fdShapeWeight(fdBlendShape(e));
        if (w == 0.0) continue;
        const uint at = e * (3u * FD_BLENDSHAPE_BLOCK) + lane / 16u * 48u + lane % 16u;  // fd::blendDeltaIndex
        sum += w * vec3(fdBlendDelta(at), fdBlendDelta(at + 16u), fdBlendDelta(at + 32u));
    }
    return sum;
}

uint vertexOf(uint group, uint v) {
    return group * (gl_WorkGroupSize.x * VERTICES_PER_INVOCATION) + v * gl_WorkGroupSize.x + gl_LocalInvocationID.x;
}

// The vertices of workgroup `group` of the face.
//
// The sums take the CPU evaluator's order of operations, term by term, and `precise` keeps
// the compiler from contracting or reordering them: the multiquadric's coefficients often
// alternate in sign, so its terms are far larger than their sum, and another rounding of
// them shows at 1e-5 of the face (docs/BENCHMARKS.md, the GPU against the CPU).
void deformGroup(uint group) {
    vec3 P[VERTICES_PER_INVOCATION];
    precise vec3 sum[VERTICES_PER_INVOCATION];
    for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
        P[v] = fdRest(min(vertexOf(group, v), fdVertexCount - 1u));  // past the end: a repeat, never stored
        sum[v] = vec3(0.0);
    }
    const uint n = fdFeatureCount;
    if (fdMethod == FD_METHOD_GRBF) {
        const bool inverse = fdGrbfKernel == FD_KERNEL_INVERSE_MULTIQUADRIC;
        for (uint j = 0u; j < n; ++j) {
            const float r2 = fdCenter(j).w;
            const vec3 c = fdCoeff(j).xyz;
            for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
                const float g = fdGrbfDistance(min(vertexOf(group, v), fdVertexCount - 1u) * n + j);
                precise const float q = sqrt(g * g + r2);
                sum[v] += c * (inverse ? 1.0 / q : q);
            }
        }
    } else if (fdMethod == FD_METHOD_HYBRID || fdMethod == FD_METHOD_RBF) {
        // sum_j c_j sqrt(|P - m_j|^2 + r_j^2), unrolled by two features.
        uint j = 0u;
        for (; j + 1u < n; j += 2u) {
            const vec4 m0 = fdCenter(j), m1 = fdCenter(j + 1u);
            const vec3 c0 = fdCoeff(j).xyz, c1 = fdCoeff(j + 1u).xyz;
            for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
                precise const vec3 d0 = P[v] - m0.xyz, d1 = P[v] - m1.xyz;
                precise const float q0 = d0.x * d0.x + d0.y * d0.y + d0.z * d0.z + m0.w, q1 = d1.x * d1.x + d1.y * d1.y + d1.z * d1.z + m1.w;
                sum[v] += c0 * sqrt(q0);
                sum[v] += c1 * sqrt(q1);
            }
        }
        if (j < n) {
            const vec4 m0 = fdCenter(j);
            const vec3 c0 = fdCoeff(j).xyz;
            for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
                precise const vec3 d0 = P[v] - m0.xyz;
                precise const float q0 = d0.x * d0.x + d0.y * d0.y + d0.z * d0.z + m0.w;
                sum[v] += c0 * sqrt(q0);
            }
        }
    }
    for (uint v = 0u; v < VERTICES_PER_INVOCATION; ++v) {
        const uint p = vertexOf(group, v);
        if (p >= fdVertexCount) break;
        precise vec3 s = sum[v];
        if (fdMethod == FD_METHOD_PBW) s = localDisplacement(p, P[v]);
        else if (fdMethod == FD_METHOD_BIHARMONIC) s = biharmonicDisplacement(p);
        else if (fdMethod == FD_METHOD_BLENDSHAPES) s = blendDisplacement(p) + biharmonicDisplacement(p);
        else if (fdMethod == FD_METHOD_BLENDSHAPES_ONLY) s = blendDisplacement(p);
        else if (fdMethod == FD_METHOD_HYBRID) s = fdAlpha * localDisplacement(p, P[v]) + (1.0 - fdAlpha) * s;
        precise const vec3 q = P[v] + s;
        fdWriteOutput(p, q);
        if (fdWritesNormals) fdWriteDeformed(p, vec4(q, 0.0));
    }
}
