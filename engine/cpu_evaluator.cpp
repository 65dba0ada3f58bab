#include "engine/cpu_evaluator.h"

#include <cmath>
#include <string>

#include <omp.h>

namespace fd {
namespace {

/// Eq. 8: inverse-square-distance weighted mean of at most 3 feature displacements.
Eigen::Vector3f localDisplacement(const RigTables& rig, const FrameParams& frame, int p, const float* P) {
    float num[3] = {0.f, 0.f, 0.f}, den = 0.f;
    for (int k = 0; k < 3; ++k) {
        const int i = rig.pbwFeature[3 * p + k];
        if (i < 0) break;
        const float w = rig.pbwWeight[3 * p + k] * frame.present[i];
        if (w == 0.f) continue;
        const float* f = &frame.featurePosition[3 * i];
        const float* s = &frame.displacement[3 * i];
        const float dx = P[0] - f[0], dy = P[1] - f[1], dz = P[2] - f[2];
        const float d2 = dx * dx + dy * dy + dz * dz;
        if (d2 <= 1e-30f) return {s[0], s[1], s[2]};  // the limit d_ip -> 0
        const float q = w / d2;
        num[0] += q * s[0], num[1] += q * s[1], num[2] += q * s[2];
        den += q;
    }
    if (den == 0.f) return Eigen::Vector3f::Zero();
    return {num[0] / den, num[1] / den, num[2] / den};
}

/// Eq. 10: sum_j c_j sqrt(|P - m_j|^2 + r_j^2).
Eigen::Vector3f globalDisplacement(const RigTables& rig, const FrameParams& frame, const float* P) {
    float sum[3] = {0.f, 0.f, 0.f};
    for (int j = 0; j < rig.featureCount; ++j) {
        const float* m = &rig.featureRest[3 * j];
        const float dx = P[0] - m[0], dy = P[1] - m[1], dz = P[2] - m[2];
        const float psi = std::sqrt(dx * dx + dy * dy + dz * dz + rig.globalRadiusSquared[j]);
        const float* c = &frame.globalCoeff[3 * j];
        sum[0] += c[0] * psi, sum[1] += c[1] * psi, sum[2] += c[2] * psi;
    }
    return {sum[0], sum[1], sum[2]};
}

/// GRBF: sum_j c_j kernel(G(p, j), r_j) with the precomputed geodesic table.
Eigen::Vector3f grbfDisplacement(const RigTables& rig, const FrameParams& frame, int p) {
    float sum[3] = {0.f, 0.f, 0.f};
    const float* g = &rig.grbfDistance[static_cast<size_t>(p) * rig.featureCount];
    const bool inverse = rig.grbfKernel == RadialKernel::InverseMultiquadric;
    for (int j = 0; j < rig.featureCount; ++j) {
        const float q = std::sqrt(g[j] * g[j] + rig.grbfRadiusSquared[j]);
        const float k = inverse ? 1.f / q : q;
        const float* c = &frame.grbfCoeff[3 * j];
        sum[0] += c[0] * k, sum[1] += c[1] * k, sum[2] += c[2] * k;
    }
    return {sum[0], sum[1], sum[2]};
}

}  // namespace

Eigen::Vector3f vertexDisplacement(const RigTables& rig, const FrameParams& frame, int p) {
    const float* P = &rig.restPositions[3 * static_cast<size_t>(p)];
    switch (frame.method) {
        case DeformationMethod::Pbw: return localDisplacement(rig, frame, p, P);
        case DeformationMethod::Rbf: return globalDisplacement(rig, frame, P);
        case DeformationMethod::Grbf: return grbfDisplacement(rig, frame, p);
        case DeformationMethod::Hybrid: break;
    }
    return frame.alpha * localDisplacement(rig, frame, p, P) + (1.f - frame.alpha) * globalDisplacement(rig, frame, P);
}

void evaluateOnCpu(const RigTables& rig, const FrameParams& frame, float* positions, float* normals) {
#pragma omp parallel for schedule(static)
    for (int p = 0; p < rig.vertexCount; ++p) {
        const Eigen::Vector3f s = vertexDisplacement(rig, frame, p);
        for (int c = 0; c < 3; ++c) positions[3 * p + c] = rig.restPositions[3 * p + c] + s[c];
    }
    if (normals) computeVertexNormals(positions, rig.vertexFans, rig.vertexCount, normals);
}

Result<void> CpuEvaluator::evaluate(const FrameParams& frame, float* positions, float* normals) {
    evaluateOnCpu(m_rig, frame, positions, normals);
    return {};
}

std::string CpuEvaluator::description() const { return "cpu (" + std::to_string(omp_get_max_threads()) + " threads)"; }

}  // namespace fd
