#pragma once
// Counts the allocations of this test binary's own code: malloc, calloc and realloc are
// wrapped at link time (-Wl,--wrap=..., see tests/CMakeLists.txt) and the global operator
// new is replaced. Code in shared libraries that calls malloc itself (a Vulkan driver, the
// loader, the window system) is not counted.

namespace fd::test {

/// Allocations so far in this process (as counted).
long allocationsSoFar();

}  // namespace fd::test
