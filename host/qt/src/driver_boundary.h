#pragma once
/// \file driver_boundary.h
/// Where facedrive's code ends and the Vulkan driver's begins, for counting allocations:
/// the command-recording entry points facedrive calls (its runtime through the
/// vkGetInstanceProcAddr it is given, the draw through volk) wrapped so that the
/// allocations made inside them (lavapipe and the validation layer allocate as they
/// record) are not counted as facedrive's.
#include <vulkan/vulkan.h>

namespace fd::qt {

/// A vkGetInstanceProcAddr handing out the wrapped recording calls (and a wrapped
/// vkGetDeviceProcAddr that does), the rest as `real` gives them.
PFN_vkGetInstanceProcAddr boundaryGetInstanceProcAddr(PFN_vkGetInstanceProcAddr real);

/// volk's recording calls (after volkLoadDevice) replaced by the wrapped ones.
void wrapVolkRecordingCalls();

}  // namespace fd::qt
