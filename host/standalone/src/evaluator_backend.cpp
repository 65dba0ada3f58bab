#include <facedrive/standalone/evaluator_backend.h>

#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/standalone/gpu_evaluator.h>

namespace fd::standalone {

Result<EvaluatorBackend> makeEvaluatorBackend(const std::string& name, const RigTables& rig, const StandaloneDeviceOptions& deviceOptions) {
    EvaluatorBackend b;
    if (name == "cpu") {
        b.evaluator = std::make_unique<CpuEvaluator>(rig);
        return b;
    }
    if (name != "vulkan") return makeOptionError(ErrorCode::InvalidInput, "backend", "no evaluator " + name + " (cpu or vulkan)");
    auto device = StandaloneDevice::create(deviceOptions);
    if (!device) return prefixed(device.error(), "the vulkan backend: ");
    b.device = std::move(*device);
    auto evaluator = GpuEvaluator::create(*b.device, rig);
    if (!evaluator) return prefixed(evaluator.error(), "the vulkan backend: ");
    b.evaluator = std::move(*evaluator);
    return b;
}

}  // namespace fd::standalone
