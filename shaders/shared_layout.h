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
#define FD_WORKGROUP_SIZE 64  /* the default; pipelines specialise the size per device */

/* Methods (match fd::DeformationMethod): the deform pass's specialisation constant 1. */
#define FD_METHOD_HYBRID 0
#define FD_METHOD_PBW 1
#define FD_METHOD_RBF 2
#define FD_METHOD_GRBF 3
#define FD_METHOD_BIHARMONIC 4
#define FD_METHOD_BLENDSHAPES 5       /* the blend, plus the biharmonic interpolant of the residual */
#define FD_METHOD_BLENDSHAPES_ONLY 6  /* the blend alone */
#define FD_METHOD_COUNT 7

/* Weights per vertex of the biharmonic method (fd::kBiharmonicWeightsPerVertex). */
#define FD_BIHARMONIC_WEIGHTS 16

/* Vertices per block of the blendshape table (fd::kBlendshapeBlock), and the most shapes
 * a GPU rig may have: their weights take the kernel block's first 4 x FD_MAX_FEATURES floats. */
#define FD_BLENDSHAPE_BLOCK 64
#define FD_MAX_SHAPES 2048

/* Kernels of the GRBF baseline: the deform pass's specialisation constant 2. */
#define FD_KERNEL_MULTIQUADRIC 0
#define FD_KERNEL_INVERSE_MULTIQUADRIC 1

/* Most features a GPU rig may have: the per-frame frame and kernel blocks below are
 * uniform buffers of 2 x FD_MAX_FEATURES vec4 = 16 KiB, the guaranteed maxUniformBufferRange. */
#define FD_MAX_FEATURES 512

/* Set 0. Rig tables (storage buffers) are written once by the upload. */
#define FD_BINDING_REST_POSITIONS 0  /* float[3V] */
#define FD_BINDING_PBW_FEATURE 1     /* int[3V], -1 unused */
#define FD_BINDING_PBW_WEIGHT 2      /* float[3V] */
#define FD_BINDING_GRBF_DISTANCE 3   /* float[V n], geodesic G(p, j) */
#define FD_BINDING_FAN_OFFSETS 4     /* int[V+1], into the fan ring */
#define FD_BINDING_FAN_RING 5        /* int[], one-ring fans (facedrive/runtime/vertex_normals.h) */
#define FD_BINDING_BIHARMONIC_FEATURE 6  /* int[V FD_BIHARMONIC_WEIGHTS]; compact: uint[V FD_BIHARMONIC_WEIGHTS], feature | weight steps << 16 */
#define FD_BINDING_BIHARMONIC_WEIGHT 7   /* float[V FD_BIHARMONIC_WEIGHTS]; compact: unused */
#define FD_BINDING_BLEND_BLOCKS 8        /* uint[blocks + 1]: each block's first entry (fd::BlendshapeTable) */
#define FD_BINDING_BLEND_SHAPES 9        /* uint[entries]: each entry's shape */
#define FD_BINDING_BLEND_DELTAS 10       /* float[entries 3 FD_BLENDSHAPE_BLOCK]: x[16] y[16] z[16] per 16 of the block's vertices */
/* Per frame slot, uniform: vec4[2n] = featurePosition.xyz + present, then displacement
 * (FD_FRAME_BLOCK_FLOATS). Uniform, not storage: llvmpipe loads storage buffers lane by
 * lane but gathers uniform data with vector loads, and the PBW and biharmonic passes
 * read it at each vertex's features. */
#define FD_BINDING_FRAME 11
#define FD_FRAME_BLOCK_FLOATS (8 * FD_MAX_FEATURES)
/* Per frame slot, uniform: the RBF sum's centres and coefficients (FdKernelBlock). */
#define FD_BINDING_KERNEL 12
/* The caller's output buffer, float[], interleaved vertices. */
#define FD_BINDING_OUTPUT 13
/* Per frame slot, storage: vec4[V], the deformed positions packed for the normals pass
 * (one 16-byte load per neighbour instead of three strided floats from the output). */
#define FD_BINDING_DEFORMED 14
#define FD_BINDING_COUNT 15
#define FD_TABLE_BINDING_COUNT 11  /* bindings 0 .. 10 live in the rig's table buffer */

/* Layout of the FD_BINDING_KERNEL block (std140 = std430 for vec4 arrays): for rbf and
 * hybrid centre[j] = (m_j, r_j^2) and coeff[j] = c_j of the global multiquadric; for grbf
 * centre[j].w = r_j^2 of the GRBF kernel and coeff[j] its coefficients; for the
 * blendshape methods the weights, four to a centre[] entry. Uniform data is what a CPU
 * driver (lavapipe) and GPUs read fastest when all lanes read one j. */
#define FD_KERNEL_BLOCK_FLOATS (8 * FD_MAX_FEATURES)

/* Push constants of both passes (deform, then normals). */
struct FdPushConstants {
    uint vertexCount;
    uint featureCount;
    float alpha;          /* hybrid blend (the method is the pipeline's) */
    uint outStride;       /* floats per output vertex */
    uint outPosition;     /* float offset of the position inside a vertex */
    uint outNormal;       /* float offset of the normal, or FD_NO_NORMALS */
    uint outBase;         /* floats from the bound descriptor offset to vertex 0 */
    float biharmonicScale; /* compact biharmonic tables: the weight of one step */
};
#define FD_NO_NORMALS 0xFFFFFFFFu

/* A batch (facedrive/vulkan/gpu_batch.h): one record per face, in a storage buffer read
 * through its device address. Addresses are (low, high) 32-bit halves. */
#define FD_ADDRESS_REST_POSITIONS 0  /* the rig tables, by FD_BINDING_* (0 .. 10) */
#define FD_ADDRESS_FRAME 11          /* the face's frame block of this slot */
#define FD_ADDRESS_KERNEL 12         /* the face's kernel block of this slot */
#define FD_ADDRESS_OUTPUT 13         /* the output's vertex 0 */
#define FD_ADDRESS_COUNT 14
/* The batch's own buffers of a slot, set 0 of the batch passes: every face's packed
 * positions and fan tables one after the other, read by the normals pass through
 * descriptors (llvmpipe loads through an address at half the speed). */
#define FD_BATCH_BINDING_FAN_OFFSETS 0  /* int[], each face's fan offsets (its own ring's indices) */
#define FD_BATCH_BINDING_FAN_RING 1     /* int[], each face's fan ring (its own vertex indices) */
#define FD_BATCH_BINDING_DEFORMED 2     /* vec4[], each face's deformed positions */
#define FD_BATCH_BINDING_COUNT 3
struct FdFaceRecord {
    uint firstDeformGroup;   /* the face's first workgroup in the deform dispatch */
    uint firstNormalsGroup;  /* and in the normals dispatch */
    uint vertexCount;
    uint featureCount;       /* the method, GRBF kernel and table format are the pipeline's */
    float alpha;
    float biharmonicScale;
    uint outStride;
    uint outPosition;
    uint outNormal;          /* or FD_NO_NORMALS */
    uint address[2 * FD_ADDRESS_COUNT];
    uint vertexBase;         /* the face's first vertex in FD_BATCH_BINDING_DEFORMED */
    uint fanOffsetBase;      /* and first entry in FD_BATCH_BINDING_FAN_OFFSETS */
    uint fanRingBase;        /* and FD_BATCH_BINDING_FAN_RING */
    uint shapeCount;         /* blendshapes: the weights in the kernel block */
    uint pad[3];             /* 176 bytes: a multiple of 16 */
};

/* Push constants of the batch passes. */
struct FdBatchPushConstants {
    uint recordsLow, recordsHigh;  /* the device address of the dispatch's first FdFaceRecord */
    uint faceCount;                /* records of the dispatch's faces */
    uint pad;
};

#ifdef __cplusplus
}  // namespace fd::gpu
#endif
#endif
