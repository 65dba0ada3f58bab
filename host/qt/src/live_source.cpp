#include "live_source.h"

namespace fd::qt {

Result<std::unique_ptr<LiveSource>> LiveSource::open(const std::string& rigPath, const std::string& url, const std::string& method) {
    std::unique_ptr<LiveSource> s(new LiveSource());
    auto address = live::parseUdpUrl(url, "listen");
    if (!address) return address.error();
    if (auto loaded = s->loadRig(rigPath); !loaded) return loaded.error();
    if (auto used = s->useMethod(method.empty() ? methodName(s->m_rig.runtime.defaultMethod()) : method); !used) return used.error();
    auto receiver = live::UdpReceiver::bind(*address);
    if (!receiver) return receiver.error();
    s->m_receiver.emplace(std::move(*receiver));
    return s;
}

Result<void> LiveSource::useMethod(const std::string& method) {
    const auto m = runnable(method);
    if (!m) return m.error();
    CapturePlanOptions options;
    options.solve.method = *m;
    options.solve.alpha = m_rig.file.alpha.value_or(0.5);
    auto plan = CapturePlan::create(m_rig.runtime, m_rig.file, options);
    if (!plan) return plan.error();
    auto chain = plan->live();
    if (!chain) return chain.error();
    m_session.emplace(std::move(*chain), plan->solver());
    m_plan.emplace(std::move(*plan));
    m_method = methodName(*m);
    return {};
}

Result<bool> LiveSource::pose(int, FrameParams& params) {
    auto first = m_receiver->receive(0);
    if (!first) return first.error();
    if (!*first) return false;
    const auto more = [&]() -> std::optional<std::span<const uint8_t>> {
        auto next = m_receiver->receive(0);
        return next && *next ? std::optional<std::span<const uint8_t>>(**next) : std::nullopt;
    };
    m_session->receive(**first, more);
    bool applied = false;
    while (const std::optional<live::Outcome> outcome = m_session->acceptNext()) applied |= *outcome == live::Outcome::Applied;
    if (applied) params = m_session->params();
    return applied;
}

}  // namespace fd::qt
