#pragma once
/// \file evaluator_backend.h
/// The evaluator a tool runs a rig on, by name: `cpu` (the CPU evaluator) or `vulkan`
/// (GpuEvaluator on a StandaloneDevice: FACEDRIVE_VULKAN_DEVICE, else the first GPU, else
/// lavapipe).

#include <memory>
#include <string>

#include <facedrive/runtime/evaluator.h>
#include <facedrive/runtime/rig_tables.h>
#include <facedrive/standalone/standalone_device.h>

namespace fd::standalone {

/// An evaluator and, for Vulkan, the device it runs on (declared first, destroyed last;
/// replaced, the old evaluator goes before its device too).
struct EvaluatorBackend {
    std::unique_ptr<StandaloneDevice> device;
    std::unique_ptr<Evaluator> evaluator;

    EvaluatorBackend() = default;
    EvaluatorBackend(EvaluatorBackend&&) = default;
    EvaluatorBackend& operator=(EvaluatorBackend&& other) noexcept {
        evaluator.reset();
        device = std::move(other.device);
        evaluator = std::move(other.evaluator);
        return *this;
    }
};

/// The backend `name` ("cpu" or "vulkan") for a rig's tables; Vulkan's device chosen by
/// `deviceOptions`.
Result<EvaluatorBackend> makeEvaluatorBackend(const std::string& name, const RigTables& rig, const StandaloneDeviceOptions& deviceOptions = {});

/// A failure the CPU evaluator can carry on after: the device lost, or out of device or
/// host memory on it.
bool isDeviceFailure(const Error& error);

}  // namespace fd::standalone
