#include "backend.h"

#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/standalone/gpu_evaluator.h>

namespace fd::cli {

Result<Backend> makeBackend(const std::string& name, const RigTables& rig) {
    Backend b;
    if (name == "cpu") {
        b.evaluator = std::make_unique<CpuEvaluator>(rig);
        return b;
    }
    auto device = vk::StandaloneDevice::create();
    if (!device) return prefixed(device.error(), "--backend vulkan: ");
    b.device = std::move(*device);
    auto evaluator = vk::GpuEvaluator::create(*b.device, rig);
    if (!evaluator) return prefixed(evaluator.error(), "--backend vulkan: ");
    b.evaluator = std::move(*evaluator);
    return b;
}

void addBackendOption(CLI::App* app, std::string& backend) {
    app->add_option("--backend", backend, "Evaluator: cpu, or vulkan (device from FACEDRIVE_VULKAN_DEVICE, else the first GPU, else lavapipe)")
        ->check(CLI::IsMember({"cpu", "vulkan"}))->capture_default_str();
}

}  // namespace fd::cli
