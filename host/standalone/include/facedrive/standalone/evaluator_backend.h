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

/// An evaluator and, for Vulkan, the device it runs on (declared first, destroyed last).
struct EvaluatorBackend {
    std::unique_ptr<StandaloneDevice> device;
    std::unique_ptr<Evaluator> evaluator;
};

/// The backend `name` ("cpu" or "vulkan") for a rig's tables; Vulkan's device chosen by
/// `deviceOptions`.
Result<EvaluatorBackend> makeEvaluatorBackend(const std::string& name, const RigTables& rig, const StandaloneDeviceOptions& deviceOptions = {});

}  // namespace fd::standalone
