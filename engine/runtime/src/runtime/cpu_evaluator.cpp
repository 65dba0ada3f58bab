#include <facedrive/runtime/cpu_evaluator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <omp.h>

#include "core/simd_clones.h"

namespace fd {
namespace {

/// Vertices per SIMD block (RigTables pads its x, y, z arrays to a multiple of this).
constexpr int kBlock = 16;

/// The centres and coefficients of one frame's global sum, as separate arrays: views into
/// storage the caller keeps (an evaluator's, reused: a frame allocates nothing).
struct KernelTerms {
    const float *mx = nullptr, *my = nullptr, *mz = nullptr, *r2 = nullptr, *cx = nullptr, *cy = nullptr, *cz = nullptr;
    KernelTerms(const RigTables& r, const FrameParams& f, size_t n, std::vector<float>& storage) {
        storage.resize(7 * n);
        float* s = storage.data();
        for (size_t j = 0; j < n; ++j) {
            s[j] = r.featureRest[3 * j], s[n + j] = r.featureRest[3 * j + 1], s[2 * n + j] = r.featureRest[3 * j + 2];
            s[3 * n + j] = r.globalRadiusSquared[j];
            s[4 * n + j] = f.globalCoeff[3 * j], s[5 * n + j] = f.globalCoeff[3 * j + 1], s[6 * n + j] = f.globalCoeff[3 * j + 2];
        }
        mx = s, my = s + n, mz = s + 2 * n, r2 = s + 3 * n, cx = s + 4 * n, cy = s + 5 * n, cz = s + 6 * n;
    }
};

/// Eq. 10 for kBlock vertices: sum_j c_j sqrt(|P - m_j|^2 + r_j^2), vectorised across vertices.
FD_SIMD_CLONES void multiquadricBlock(const float* px, const float* py, const float* pz, const KernelTerms& k, int n, float* sx, float* sy, float* sz) {
    float ax[kBlock] = {}, ay[kBlock] = {}, az[kBlock] = {};
    for (int j = 0; j < n; ++j) {
        const float mx = k.mx[j], my = k.my[j], mz = k.mz[j], r2 = k.r2[j], cx = k.cx[j], cy = k.cy[j], cz = k.cz[j];
#pragma omp simd
        for (int i = 0; i < kBlock; ++i) {
            const float dx = px[i] - mx, dy = py[i] - my, dz = pz[i] - mz;
            const float psi = std::sqrt(dx * dx + dy * dy + dz * dz + r2);
            ax[i] += cx * psi;
            ay[i] += cy * psi;
            az[i] += cz * psi;
        }
    }
    for (int i = 0; i < kBlock; ++i) sx[i] = ax[i], sy[i] = ay[i], sz[i] = az[i];
}

/// Eq. 8 for `count` <= kBlock vertices: the inverse-square-distance weighted mean of at
/// most 3 feature displacements, branch-free so that it vectorises across vertices (the
/// gathers of feature data become vector gathers). A vertex on its feature (d -> 0)
/// gets q = w / 1e-30, which outweighs the others: the limit, the feature's displacement.
FD_SIMD_CLONES void pbwBlock(const float* px, const float* py, const float* pz, const int* feature, const float* weight, const FrameParams& frame, int count,
                             float* sx, float* sy, float* sz) {
    const float* fp = frame.featurePosition.data();
    const float* fs = frame.displacement.data();
    const float* present = frame.present.data();
#pragma omp simd
    for (int i = 0; i < count; ++i) {
        float nx = 0.f, ny = 0.f, nz = 0.f, den = 0.f;
        for (int k = 0; k < 3; ++k) {
            const int raw = feature[3 * i + k];
            const int f = std::max(raw, 0);  // an unused slot (-1) reads feature 0 with weight 0: loads stay unconditional
            const float w = weight[3 * i + k] * present[f] * static_cast<float>(raw >= 0);
            const float dx = px[i] - fp[3 * f], dy = py[i] - fp[3 * f + 1], dz = pz[i] - fp[3 * f + 2];
            const float q = w / std::max(dx * dx + dy * dy + dz * dz, 1e-30f);
            nx += q * fs[3 * f], ny += q * fs[3 * f + 1], nz += q * fs[3 * f + 2];
            den += q;
        }
        const float inv = static_cast<float>(den > 0.f) / std::max(den, 1e-30f);
        sx[i] = nx * inv, sy[i] = ny * inv, sz[i] = nz * inv;
    }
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

/// Screened biharmonic interpolant: the vertex's K weights of the feature displacements.
Eigen::Vector3f biharmonicDisplacement(const RigTables& rig, const FrameParams& frame, int p) {
    const size_t first = static_cast<size_t>(p) * kBiharmonicWeightsPerVertex;
    float sum[3] = {0.f, 0.f, 0.f};
    if (!rig.biharmonicCompact.empty()) {
        for (int k = 0; k < kBiharmonicWeightsPerVertex; ++k) {
            const uint32_t slot = rig.biharmonicCompact[first + k];
            const float w = compactBiharmonicWeight(slot, rig.biharmonicWeightScale);
            const float* s = &frame.displacement[3 * static_cast<size_t>(slot & 0xFFFFu)];
            sum[0] += w * s[0], sum[1] += w * s[1], sum[2] += w * s[2];
        }
        return {sum[0], sum[1], sum[2]};
    }
    for (int k = 0; k < kBiharmonicWeightsPerVertex; ++k) {
        const float w = rig.biharmonicWeight[first + k];
        const float* s = &frame.displacement[3 * static_cast<size_t>(rig.biharmonicFeature[first + k])];
        sum[0] += w * s[0], sum[1] += w * s[1], sum[2] += w * s[2];
    }
    return {sum[0], sum[1], sum[2]};
}

/// The blend of the frame's blendshapes for the kBlock vertices from `first` (one group of
/// lanes of a kBlendshapeBlock block), added to sx, sy, sz. Shapes at weight 0 are
/// skipped: their deltas are not read.
static_assert(kBlock == kBlendshapeLanes, "a SIMD block is one group of an entry's lanes");
FD_SIMD_CLONES void blendBlock(const BlendshapeTable& table, const float* weights, int first, float* sx, float* sy, float* sz) {
    const size_t block = static_cast<size_t>(first / kBlendshapeBlock), lane = static_cast<size_t>(first % kBlendshapeBlock);
    float ax[kBlock], ay[kBlock], az[kBlock];  // the sums stay in registers across the entries
    for (int i = 0; i < kBlock; ++i) ax[i] = sx[i], ay[i] = sy[i], az[i] = sz[i];
    const uint32_t end = table.blockStart[block + 1];
    for (uint32_t e = table.blockStart[block]; e < end; ++e) {
        const float w = weights[table.entryShape[e]];
        if (w == 0.0f) continue;
        const float* d = &table.entryDelta[blendDeltaIndex(e, lane, 0)];  // all 16 lanes: the deltas are zero past the last vertex
#pragma omp simd
        for (int i = 0; i < kBlock; ++i) {
            ax[i] += w * d[i];
            ay[i] += w * d[kBlendshapeLanes + i];
            az[i] += w * d[2 * kBlendshapeLanes + i];
        }
    }
    for (int i = 0; i < kBlock; ++i) sx[i] = ax[i], sy[i] = ay[i], sz[i] = az[i];
}

/// One face's frame, ready for its blocks of vertices to be evaluated on any thread.
struct FaceJob {
    const RigTables& rig;
    const FrameParams& frame;
    float* positions;
    bool global, local;
    KernelTerms terms;  // of the global sum, when the method has one

    FaceJob(const RigTables& r, const FrameParams& f, float* p, std::vector<float>& termStorage)
        : rig(r), frame(f), positions(p), global(f.method == DeformationMethod::Hybrid || f.method == DeformationMethod::Rbf),
          local(f.method == DeformationMethod::Hybrid || f.method == DeformationMethod::Pbw),
          terms(r, f, static_cast<size_t>(global ? r.featureCount : 0), termStorage) {}
    int blocks() const { return (rig.vertexCount + kBlock - 1) / kBlock; }

    /// The positions of block `b`'s vertices.
    void evaluateBlock(int b) const { evaluateBlockInto(b, positions + 3 * static_cast<size_t>(b) * kBlock); }

    /// The positions of block `b`'s vertices into `out` (3 per vertex, from the block's first).
    void evaluateBlockInto(int b, float* out) const {
        const int n = rig.featureCount;
        const int first = b * kBlock;
        const int count = std::min(kBlock, rig.vertexCount - first);
        float gx[kBlock] = {}, gy[kBlock] = {}, gz[kBlock] = {}, lx[kBlock] = {}, ly[kBlock] = {}, lz[kBlock] = {};
        if (global) multiquadricBlock(&rig.restX[first], &rig.restY[first], &rig.restZ[first], terms, n, gx, gy, gz);
        if (local)
            pbwBlock(&rig.restX[first], &rig.restY[first], &rig.restZ[first], &rig.pbwFeature[3 * static_cast<size_t>(first)],
                     &rig.pbwWeight[3 * static_cast<size_t>(first)], frame, count, lx, ly, lz);
        if (usesBlendshapes(frame.method)) blendBlock(rig.blendshapes, frame.weights.data(), first, gx, gy, gz);
        for (int i = 0; i < count; ++i) {
            const int p = first + i;
            Eigen::Vector3f s(gx[i], gy[i], gz[i]);
            if (frame.method == DeformationMethod::Pbw) s = Eigen::Vector3f(lx[i], ly[i], lz[i]);
            else if (frame.method == DeformationMethod::Grbf) s = grbfDisplacement(rig, frame, p);
            else if (frame.method == DeformationMethod::Biharmonic) s = biharmonicDisplacement(rig, frame, p);
            else if (frame.method == DeformationMethod::Blendshapes) s += biharmonicDisplacement(rig, frame, p);  // the blend, and the residual
            else if (frame.method == DeformationMethod::Hybrid) s = frame.alpha * Eigen::Vector3f(lx[i], ly[i], lz[i]) + (1.f - frame.alpha) * s;
            for (int c = 0; c < 3; ++c) out[3 * i + c] = rig.restPositions[3 * p + c] + s[c];
        }
    }
};

void evaluateFace(const RigTables& rig, const FrameParams& frame, float* positions, float* normals, std::vector<float>& termStorage,
                  int threads = omp_get_max_threads()) {
    const FaceJob job(rig, frame, positions, termStorage);
    const int blocks = job.blocks();
    const int chunks = normals ? (rig.vertexCount + kNormalsChunk - 1) / kNormalsChunk : 0;
#pragma omp parallel num_threads(threads)  // one region for both loops: the threads wake once
    {
#pragma omp for schedule(static)
        for (int b = 0; b < blocks; ++b) job.evaluateBlock(b);
#pragma omp for schedule(static)
        for (int c = 0; c < chunks; ++c)
            computeVertexNormalRange(positions, rig.vertexFans, c * kNormalsChunk, std::min(rig.vertexCount, (c + 1) * kNormalsChunk), normals);
    }
}

}  // namespace

void evaluateOnCpu(const RigTables& rig, const FrameParams& frame, float* positions, float* normals) {
    std::vector<float> termStorage;
    evaluateFace(rig, frame, positions, normals, termStorage);
}

void evaluateBatchOnCpu(const std::vector<CpuBatchFace>& faces) {
    // One parallel loop over every face's blocks (prefix sums say whose block is whose),
    // so that small faces do not each pay for a parallel region and threads stay busy.
    std::vector<FaceJob> jobs;
    jobs.reserve(faces.size());
    std::vector<std::vector<float>> termStorage(faces.size());
    std::vector<int> firstBlock(1, 0), firstChunk(1, 0);
    for (const CpuBatchFace& f : faces) {
        jobs.emplace_back(*f.rig, *f.frame, f.positions, termStorage[jobs.size()]);
        firstBlock.push_back(firstBlock.back() + jobs.back().blocks());
        firstChunk.push_back(firstChunk.back() + (f.normals ? (f.rig->vertexCount + kNormalsChunk - 1) / kNormalsChunk : 0));
    }
    const auto owner = [](const std::vector<int>& first, int unit) {
        return static_cast<size_t>(std::upper_bound(first.begin(), first.end(), unit) - first.begin() - 1);
    };
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (int b = 0; b < firstBlock.back(); ++b) {
            const size_t face = owner(firstBlock, b);
            jobs[face].evaluateBlock(b - firstBlock[face]);
        }
#pragma omp for schedule(static)
        for (int c = 0; c < firstChunk.back(); ++c) {
            const size_t face = owner(firstChunk, c);
            const CpuBatchFace& f = faces[face];
            const int first = (c - firstChunk[face]) * kNormalsChunk;
            computeVertexNormalRange(f.positions, f.rig->vertexFans, first, std::min(first + kNormalsChunk, f.rig->vertexCount), f.normals);
        }
    }
}

Eigen::Vector3f evaluateVertexOnCpu(const RigTables& rig, const FrameParams& frame, int vertex, std::vector<float>& termStorage) {
    const FaceJob job(rig, frame, nullptr, termStorage);
    float block[3 * kBlock];
    job.evaluateBlockInto(vertex / kBlock, block);
    const int i = vertex % kBlock;
    return {block[3 * i], block[3 * i + 1], block[3 * i + 2]};
}

CpuEvaluator::CpuEvaluator(const RigTables& rig, int threads) : m_rig(rig), m_many(std::max(1, omp_get_max_threads())) {
    if (threads > 0) m_threads = threads;
    else if (m_many > 1) m_timed = 0, m_chosen = true;  // choose by timing
}

Result<void> CpuEvaluator::evaluate(const FrameParams& frame, float* positions, float* normals) {
    if (m_timed >= 2 * kTimedFrames) {
        evaluateFace(m_rig, frame, positions, normals, m_termStorage, m_threads);
        return {};
    }
    const int many = m_timed >= kTimedFrames;  // one thread first, then the many
    const auto start = std::chrono::steady_clock::now();
    evaluateFace(m_rig, frame, positions, normals, m_termStorage, many ? m_many : 1);
    m_seconds[many] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++m_timed;
    if (m_timed == kTimedFrames && m_seconds[0] < kTimedFrames * kWorthThreads) m_timed = 2 * kTimedFrames;  // stays on one: never tried
    else if (m_timed == 2 * kTimedFrames) m_threads = m_seconds[1] < 0.8 * m_seconds[0] ? m_many : 1;
    return {};
}

std::string CpuEvaluator::description() const {
    if (m_timed < 2 * kTimedFrames) return "cpu (1 or " + std::to_string(m_many) + " threads: the faster on the first frames)";
    const std::string count = std::to_string(m_threads) + (m_threads == 1 ? " thread" : " threads");
    if (!m_chosen) return "cpu (" + count + ")";
    if (m_seconds[1] == 0) return "cpu (" + count + ": a frame takes under 4 ms on one)";
    return "cpu (" + count + ": faster than " + std::to_string(m_threads == 1 ? m_many : 1) + " on the first frames)";
}

}  // namespace fd
