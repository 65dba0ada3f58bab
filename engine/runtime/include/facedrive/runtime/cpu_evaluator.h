#pragma once
/// \file cpu_evaluator.h
/// Reference (and fallback) per-frame evaluation on the CPU, in float, multi-threaded:
/// PBW local displacement (eq. 8), multiquadric global displacement (eq. 10), blend
/// (eq. 11) or GRBF, then area-weighted normals. The GPU evaluator is tested against it.

#include <vector>

#include <facedrive/runtime/evaluator.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_tables.h>

namespace fd {

/// Writes #V x 3 deformed positions (rest + displacement) and, when `normals` is not
/// null, #V x 3 unit vertex normals of the deformed mesh. Both row-major, packed.
void evaluateOnCpu(const RigTables& rig, const FrameParams& frame, float* positions, float* normals = nullptr);

/// One vertex's deformed position, exactly as evaluateOnCpu computes it (cross-validations
/// and probes ask for a few vertices); `termStorage` is reused between calls.
Eigen::Vector3f evaluateVertexOnCpu(const RigTables& rig, const FrameParams& frame, int vertex, std::vector<float>& termStorage);

/// One face of a CPU batch: its tables, its frame and where its vertices go (as for
/// evaluateOnCpu; `normals` null: positions only).
struct CpuBatchFace {
    const RigTables* rig = nullptr;
    const FrameParams* frame = nullptr;
    float* positions = nullptr;
    float* normals = nullptr;
};

/// evaluateOnCpu of many faces at once: every face's vertices shared out over the
/// threads in one parallel loop (then their normals in another), so that a crowd of small
/// faces keeps the threads as busy as one large face does. Results equal evaluateOnCpu's.
void evaluateBatchOnCpu(const std::vector<CpuBatchFace>& faces);

/// The CPU backend as an Evaluator (holds a reference to the rig's tables).
/// Its thread count: `threads` > 0 that many; 0 (the default) chosen by timing real
/// frames as they come. The first kTimedFrames run on one thread; where they take under
/// kWorthThreads each (about 250k vertices here), one it stays: waking sleeping threads (a
/// live stream's gaps put them to sleep) costs up to 10 ms at the 99th percentile on a
/// 2-core machine, more than a second thread can save on such a frame. Otherwise the next
/// kTimedFrames run on OpenMP's count, and the many stay only where they were clearly
/// faster (by 20%). The results do not depend on it.
class CpuEvaluator final : public Evaluator {
public:
    static constexpr int kTimedFrames = 8;
    static constexpr double kWorthThreads = 4e-3;  ///< seconds a frame takes on one thread before more are tried
    explicit CpuEvaluator(const RigTables& rig, int threads = 0);
    Result<void> evaluate(const FrameParams& frame, float* positions, float* normals) override;
    std::string description() const override;

private:
    const RigTables& m_rig;
    std::vector<float> m_termStorage;  // the global sum's terms, reused: a frame allocates nothing
    int m_threads = 1, m_many = 1;     // chosen; OpenMP's count
    int m_timed = 2 * kTimedFrames;    // frames timed so far (done unless choosing)
    double m_seconds[2] = {0, 0};      // one thread, many
    bool m_chosen = false;             // by timing
};

}  // namespace fd
