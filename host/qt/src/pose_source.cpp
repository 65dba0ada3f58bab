#include "pose_source.h"

#include <facedrive/io/precompute_settings.h>

namespace fd::qt {

Result<void> PoseSource::loadRig(const std::string& path) {
    auto loaded = fd::loadRig(path, rigOptions(PrecomputeSettings{}, everyMethodButGrbf()));
    if (!loaded) return loaded.error();
    m_rig = std::move(*loaded);
    return {};
}

std::vector<std::string> PoseSource::methods() const {
    std::vector<std::string> names;
    for (DeformationMethod m : kAllMethods)
        if (runnable(methodName(m))) names.push_back(methodName(m));
    return names;
}

Result<DeformationMethod> PoseSource::runnable(const std::string& name) const {
    const auto m = parseMethod(name);
    if (!m) return makeError(ErrorCode::InvalidInput, "'" + name + "' is not a method");
    if (!rig().supports(*m)) return makeError(ErrorCode::Unsupported, std::string("the rig cannot run ") + methodName(*m));
    return *m;
}

}  // namespace fd::qt
