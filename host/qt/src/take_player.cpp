#include "take_player.h"

#include <algorithm>

#include <facedrive/io/precompute_settings.h>

namespace fd::qt {

Result<std::unique_ptr<TakePlayer>> TakePlayer::open(const std::string& rigPath, const std::string& mocapPath, const std::string& method) {
    std::unique_ptr<TakePlayer> p(new TakePlayer());
    std::vector<DeformationMethod> methods;  // every table but GRBF's (a dense baseline)
    for (DeformationMethod m : kAllMethods)
        if (m != DeformationMethod::Grbf) methods.push_back(m);
    auto loaded = loadRig(rigPath, rigOptions(PrecomputeSettings{}, methods));
    if (!loaded) return loaded.error();
    p->m_rig = std::move(*loaded);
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
    const auto m = parseMethod(method);
    if (!m) return makeError(ErrorCode::InvalidInput, "'" + method + "' is not a method");
    if (!rig().supports(*m) || (usesBlendshapes(*m) && rig().blendshapes.empty()))
        return makeError(ErrorCode::Unsupported, std::string("the rig cannot run ") + methodName(*m));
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

std::vector<std::string> TakePlayer::methods() const {
    std::vector<std::string> names;
    for (DeformationMethod m : kAllMethods)
        if (rig().supports(m) && !(usesBlendshapes(m) && rig().blendshapes.empty())) names.push_back(methodName(m));
    return names;
}

}  // namespace fd::qt
