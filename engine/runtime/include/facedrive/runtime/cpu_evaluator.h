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
class CpuEvaluator final : public Evaluator {
public:
    explicit CpuEvaluator(const RigTables& rig) : m_rig(rig) {}
    Result<void> evaluate(const FrameParams& frame, float* positions, float* normals) override;
    std::string description() const override;

private:
    const RigTables& m_rig;
    std::vector<float> m_termStorage;  // the global sum's terms, reused: a frame allocates nothing
};

}  // namespace fd
