#pragma once
/// \file rig_tables.h
/// The flat float tables the evaluators read, one rig's worth (what the GPU uploads).

#include <cstdint>
#include <vector>

#include <facedrive/core/result.h>

#include <facedrive/runtime/rbf_kernels.h>
#include <facedrive/runtime/vertex_normals.h>

namespace fd {

/// Biharmonic weights kept per vertex; the dropped ones are tiny (docs/FIDELITY.md).
inline constexpr int kBiharmonicWeightsPerVertex = 16;

/// Vertices per block of the blendshape table (BlendshapeTable), and per group of lanes
/// inside one entry.
inline constexpr int kBlendshapeBlock = 64;
inline constexpr int kBlendshapeLanes = 16;

/// Every blendshape's motion of every vertex, stored sparse per shape in blocks of
/// kBlendshapeBlock consecutive vertices: for each block, the shapes that move one of its
/// vertices, each with the block's deltas in groups of 16 vertices, x[16] y[16] z[16]
/// (blendDeltaIndex). A group is 192 contiguous bytes: the CPU's 16-vertex SIMD block
/// reads three adjacent cache lines per entry, a GPU subgroup whole 64-byte segments. A
/// shape that moves none of a block's vertices costs that block nothing, and the
/// evaluators skip the shapes whose weight is 0 in a frame (most ARKit weights are, most
/// of the time).
struct BlendshapeTable {
    int shapeCount = 0;
    std::vector<uint32_t> blockStart;  ///< blocks + 1: the first entry of each block
    std::vector<uint32_t> entryShape;  ///< per entry, its shape
    std::vector<float> entryDelta;     ///< per entry, 3 x kBlendshapeBlock floats (zero past the last vertex)
    bool empty() const { return shapeCount == 0; }
    size_t entryCount() const { return entryShape.size(); }
};

/// Where entry `e`'s delta of the block's vertex `lane` (0..63) along axis `c` lies in
/// entryDelta (shaders/deform_vertex.glsl computes the same).
constexpr size_t blendDeltaIndex(size_t e, size_t lane, int c) {
    return e * 3 * kBlendshapeBlock + lane / kBlendshapeLanes * 3 * kBlendshapeLanes + static_cast<size_t>(c) * kBlendshapeLanes + lane % kBlendshapeLanes;
}

/// Flat, float, evaluator-ready copy of a rig. Row-major.
struct RigTables {
    int vertexCount = 0;
    int featureCount = 0;
    std::vector<float> restPositions;  ///< #V x 3
    /// The rest positions again as x, y, z arrays padded to a multiple of 16 vertices
    /// (repeating the last), for the CPU evaluator's SIMD loops (fillPaddedRest).
    std::vector<float> restX, restY, restZ;
    std::vector<float> featureRest;          ///< n x 3, m_i
    std::vector<int> pbwFeature;             ///< #V x 3, -1 for unused slots; slot 0 is the dominant feature
    std::vector<float> pbwWeight;            ///< #V x 3
    std::vector<float> globalRadiusSquared;  ///< n, r_j^2 of the multiquadric psi_j
    std::vector<float> grbfDistance;         ///< #V x n geodesics G(p, j), empty without GRBF
    std::vector<float> grbfRadiusSquared;    ///< n
    RadialKernel grbfKernel = RadialKernel::Multiquadric;
    std::vector<int> biharmonicFeature;   ///< #V x kBiharmonicWeightsPerVertex, empty without it
    std::vector<float> biharmonicWeight;  ///< #V x kBiharmonicWeightsPerVertex
    /// The biharmonic table in half the memory (compactBiharmonicTables): per slot one
    /// uint32, the feature in the low 16 bits and the weight in the high 16 bits, a signed
    /// count of biharmonicWeightScale steps: 64 bytes per vertex against 128. The
    /// evaluators read it instead of the two tables above whenever it is filled.
    std::vector<uint32_t> biharmonicCompact;
    float biharmonicWeightScale = 0.0f;  ///< the weight of one step
    VertexFanTable vertexFans;           ///< for normals
    BlendshapeTable blendshapes;         ///< empty without a basis
};

/// Fills restX, restY, restZ from restPositions.
void fillPaddedRest(RigTables& tables);

/// Fills biharmonicCompact from the 32-bit biharmonic tables (kept, for baking). A step is
/// the largest weight's magnitude / 32767, so a weight is off by at most half a step.
/// Fails without biharmonic tables or with more than 65,536 features.
Result<void> compactBiharmonicTables(RigTables& tables);

/// The weight of a compact slot.
inline float compactBiharmonicWeight(uint32_t slot, float scale) { return static_cast<float>(static_cast<int32_t>(slot) >> 16) * scale; }

}  // namespace fd
