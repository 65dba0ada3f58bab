#pragma once
/// \file dispatch_shape.h
/// How the deform and normals passes spread a face's vertices over a device's invocations,
/// chosen from what the device says of itself.

#include <cstdint>

#include <facedrive/vulkan/device_context.h>

namespace fd::vk {

struct DispatchShape {
    uint32_t workgroupSize = 64;         ///< invocations per workgroup (both passes)
    uint32_t verticesPerInvocation = 1;  ///< vertices one deform invocation handles, workgroupSize apart
};

/// CPU drivers (lavapipe): 8 vertices per invocation, so that each feature's centre and
/// coefficients are loaded once for 8 vertices, in workgroups of 64 (256 was no faster on
/// lavapipe, and slower for hybrid: docs/BENCHMARKS.md), or one subgroup when that is larger.
/// GPUs: one vertex per invocation, in workgroups of two subgroups (64 on 32-wide
/// subgroups, 128 on 64-wide ones), at least 64 and at most 256. Always within
/// `maxWorkgroupSize` and a whole number of subgroups where the device allows.
/// `subgroupSize` 0 (unknown) counts as 32.
DispatchShape chooseDispatchShape(VkPhysicalDeviceType type, uint32_t subgroupSize, uint32_t maxWorkgroupSize);

}  // namespace fd::vk
