#pragma once
// One Vulkan device for the whole test binary, with the validation layer on.
#include <gtest/gtest.h>

#include <facedrive/standalone/standalone_device.h>
#include <facedrive/vulkan/device_evaluator.h>

namespace fd::test {

/// The shared device, or null when none could be created (the test then skips
/// locally; under CI=true the environment has already failed the run).
standalone::StandaloneDevice* vulkanDevice();

/// The shared device's evaluator (pipelines compiled once); only with a device.
vk::DeviceEvaluator& vulkanEvaluator();

/// Skips (locally) or fails (CI=true) the current test when there is no device.
#define FD_REQUIRE_VULKAN()                                                              \
    do {                                                                                 \
        if (!::fd::test::vulkanDevice()) GTEST_SKIP() << "no Vulkan device (see setup)"; \
    } while (0)

/// Fails the current test if the validation layer reported anything since the last
/// call, listing the messages; then clears them.
void expectNoValidationMessages();

}  // namespace fd::test
