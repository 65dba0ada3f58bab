/* shared_layout.h: bindings, push constants and constants shared by the C++ host and
 * the GLSL compute shaders. Valid C++17 and GLSL 450 (with GL_GOOGLE_include_directive).
 * Contract: a change here changes both sides; the layouts must stay std430/scalar-safe
 * (only 32-bit scalars in the push-constant block). */
#ifndef FACEDRIVE_SHARED_LAYOUT_H
#define FACEDRIVE_SHARED_LAYOUT_H

#ifdef __cplusplus
#include <cstdint>
namespace fd::gpu {
typedef std::uint32_t uint;
#endif

/* Invocations per workgroup of every facedrive compute shader. */
#define FD_WORKGROUP_SIZE 64

/* Methods (match fd::DeformationMethod). */
#define FD_METHOD_HYBRID 0
#define FD_METHOD_PBW 1
#define FD_METHOD_RBF 2
#define FD_METHOD_GRBF 3

/* Kernels of the GRBF baseline. */
#define FD_KERNEL_MULTIQUADRIC 0
#define FD_KERNEL_INVERSE_MULTIQUADRIC 1

/* Set 0, storage buffers. Rig tables are written once by the upload. */
#define FD_BINDING_REST_POSITIONS 0  /* float[3V] */
#define FD_BINDING_PBW_FEATURE 1     /* int[3V], -1 unused */
#define FD_BINDING_PBW_WEIGHT 2      /* float[3V] */
#define FD_BINDING_FEATURE_REST 3    /* vec4[n]: m_j.xyz, r_j^2 of the global multiquadric */
#define FD_BINDING_GRBF_DISTANCE 4   /* float[V n], geodesic G(p, j) */
#define FD_BINDING_GRBF_RADIUS 5     /* float[n], r_j^2 of the GRBF kernel */
#define FD_BINDING_TRIANGLES 6       /* int[3F] */
#define FD_BINDING_VERTEX_FACE_OFFSETS 7  /* int[V+1] */
#define FD_BINDING_VERTEX_FACES 8    /* int[3F] */
/* Per frame slot: vec4[4n] = featurePosition.xyz + present, displacement, global
 * coefficients, GRBF coefficients (xyz used), each block n long. */
#define FD_BINDING_FRAME 9
/* The caller's output buffer, float[], interleaved vertices. */
#define FD_BINDING_OUTPUT 10
#define FD_BINDING_COUNT 11

/* Push constants of both passes (deform, then normals). */
struct FdPushConstants {
    uint vertexCount;
    uint featureCount;
    uint method;          /* FD_METHOD_* */
    float alpha;          /* hybrid blend */
    uint grbfKernel;      /* FD_KERNEL_* */
    uint outStride;       /* floats per output vertex */
    uint outPosition;     /* float offset of the position inside a vertex */
    uint outNormal;       /* float offset of the normal, or FD_NO_NORMALS */
    uint outBase;         /* floats from the bound descriptor offset to vertex 0 */
};
#define FD_NO_NORMALS 0xFFFFFFFFu

#ifdef __cplusplus
}  // namespace fd::gpu
#endif
#endif
