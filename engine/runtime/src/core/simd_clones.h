#pragma once
/// \file simd_clones.h (engine-private)
/// FD_SIMD_CLONES before a hot loop's function compiles it for AVX-512 and AVX2 as well
/// and lets the loader pick by CPU (GCC function multi-versioning), keeping one portable
/// binary. Elsewhere (Clang, other targets) it is the portable build alone.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define FD_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FD_SIMD_CLONES
#endif
