#include "support/gpu_checks.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include <facedrive/core/missing_samples.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/vertex_normals.h>

namespace fd::test {

FrameParams randomFrame(const RigRuntime& rig, DeformationMethod method, unsigned seed, const std::vector<int>& missing) {
    std::srand(seed);
    const double scale = 0.03 * boundingBoxDiagonal(rig.mesh.vertices);
    Eigen::MatrixX3d positions = rig.featureRest + scale * Eigen::MatrixX3d::Random(rig.featureCount(), 3);
    for (int i : missing) positions.row(i).setConstant(kMissing);
    auto frame = prepareFrame(rig, positions, method, 0.35);
    EXPECT_TRUE(frame.ok());
    return *frame;
}

void expectMatchesCpu(const RigRuntime& rig, const FrameParams& frame, const float* gpuPositions, const float* gpuNormals, size_t strideFloats,
                      size_t normalOffset) {
    const int nv = rig.mesh.vertexCount();
    std::vector<float> positions(3 * nv), packed(3 * nv), normals(3 * nv);
    evaluateOnCpu(rig.tables, frame, positions.data());
    for (int v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c) packed[3 * v + c] = gpuPositions[strideFloats * v + c];
    computeVertexNormals(packed.data(), rig.tables.vertexFans, nv, normals.data());
    const double tolerance = 1e-5 * boundingBoxDiagonal(rig.mesh.vertices);
    double worstP = 0, worstN = 0;
    int worstPVertex = -1, worstNVertex = -1;
    for (int v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c) {
            const double dp = std::abs(double(packed[3 * v + c]) - positions[3 * v + c]);
            if (!(dp <= worstP)) worstP = std::isnan(dp) ? std::numeric_limits<double>::infinity() : dp, worstPVertex = v;
            if (!gpuNormals) continue;
            const double dn = std::abs(double(gpuNormals[strideFloats * v + normalOffset + c]) - normals[3 * v + c]);
            if (!(dn <= worstN)) worstN = std::isnan(dn) ? std::numeric_limits<double>::infinity() : dn, worstNVertex = v;
        }
    EXPECT_LE(worstP, tolerance) << methodName(frame.method) << ": worst position at vertex " << worstPVertex;
    EXPECT_LE(worstN, 1e-4) << methodName(frame.method) << ": worst normal at vertex " << worstNVertex;
}

}  // namespace fd::test
