#pragma once
/// \file backend.h
/// The evaluator a command runs on: `cpu` or `vulkan` (a StandaloneDevice).

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include <facedrive/runtime/evaluator.h>
#include <facedrive/runtime/rig_tables.h>
#include <facedrive/standalone/standalone_device.h>

namespace fd::cli {

/// An evaluator and, for Vulkan, the device it runs on (declared first, destroyed last).
struct Backend {
    std::unique_ptr<vk::StandaloneDevice> device;
    std::unique_ptr<Evaluator> evaluator;
};

/// Creates the named backend for a rig's tables.
Result<Backend> makeBackend(const std::string& name, const RigTables& rig);

/// Registers --backend cpu|vulkan on `app`.
void addBackendOption(CLI::App* app, std::string& backend);

}  // namespace fd::cli
