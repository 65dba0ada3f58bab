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

bool isDeviceFailure(const Error& error) {
    return error.code == ErrorCode::Device &&
           (error.vkResult == VK_ERROR_DEVICE_LOST || error.vkResult == VK_ERROR_OUT_OF_DEVICE_MEMORY || error.vkResult == VK_ERROR_OUT_OF_HOST_MEMORY);
}

}  // namespace fd::standalone
