#include "take_player.h"

#include <algorithm>

namespace fd::qt {

Result<std::unique_ptr<TakePlayer>> TakePlayer::open(const std::string& rigPath, const std::string& mocapPath, const std::string& method) {
    std::unique_ptr<TakePlayer> p(new TakePlayer());
    if (auto loaded = p->loadRig(rigPath); !loaded) return loaded.error();
    CapturePlanOptions options;
    options.solve.method = p->m_rig.runtime.defaultMethod();
    options.solve.alpha = p->m_rig.file.alpha.value_or(0.5);
    auto plan = CapturePlan::create(p->m_rig.runtime, p->m_rig.file, options);
    if (!plan) return plan.error();
    p->m_plan.emplace(std::move(*plan));
    auto take = p->m_plan->takeFile(mocapPath);
    if (!take) return take.error();
    if (take->frames.frameCount() == 0) return makeError(ErrorCode::InvalidInput, mocapPath + ": the capture has no frames");
    p->m_take = std::move(*take);
    if (auto used = p->useMethod(method.empty() ? methodName(options.solve.method) : method); !used) return used.error();
    return p;
}

Result<void> TakePlayer::useMethod(const std::string& method) {
    const auto m = runnable(method);
    if (!m) return m.error();
    auto solve = m_plan->solveFor(*m, m_take.frames);
    if (!solve) return solve.error();
    m_solver.emplace(rig(), *solve);
    m_lastFrame = -2;
    m_changed = true;
    m_method = methodName(*m);
    return {};
}

Result<bool> TakePlayer::pose(int frame, FrameParams& params) {
    const int k = std::clamp(frame, 0, frameCount() - 1);
    if (k == m_lastFrame && !m_changed) return false;
    if (k != m_lastFrame + 1) m_solver->reset();  // a jump (scrubbing, a loop): no warm start from an unrelated frame
    m_lastFrame = k;
    m_changed = false;
    if (auto solved = m_solver->solve(m_take.frames.positions[static_cast<size_t>(k)], params); !solved) return solved.error();
    return true;
}

}  // namespace fd::qt
