#pragma once
/// \file allocator_tuning.h
/// Process-wide malloc settings for programs (never called by the library itself).

namespace fd::toolkit {

/// Keeps glibc from returning large blocks to the kernel after every free. The
/// precompute allocates and frees many #V x k arrays; with the default thresholds
/// each one is a fresh mmap whose pages fault in again, which costs about a fifth
/// of the heat-method time at 100k vertices. Call once at the start of main().
void tuneAllocatorForLargeArrays();

}  // namespace fd::toolkit
