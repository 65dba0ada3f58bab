#include "machine_rates.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include <omp.h>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define FD_X86 1
// GCC 12's AVX-512 headers trip -Wuninitialized on their own _mm512_undefined_ps().
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

namespace fd::cli {
namespace {

constexpr int kChains = 12;  // independent dependency chains: enough to cover FMA and sqrt latency
constexpr long kIterations = 4'000'000;

double seconds(std::chrono::steady_clock::time_point t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

#ifdef FD_X86
__attribute__((target("avx512f"))) float fma512() {
    __m512 a[kChains];
    for (int c = 0; c < kChains; ++c) a[c] = _mm512_set1_ps(1.0f + c * 1e-3f);
    const __m512 m = _mm512_set1_ps(0.999999f), b = _mm512_set1_ps(1e-6f);
    for (long i = 0; i < kIterations; ++i)
        for (int c = 0; c < kChains; ++c) a[c] = _mm512_fmadd_ps(a[c], m, b);
    float sum = 0;
    for (int c = 0; c < kChains; ++c) sum += _mm512_reduce_add_ps(a[c]);
    return sum;
}
__attribute__((target("avx512f"))) float sqrt512() {
    __m512 a[kChains];
    for (int c = 0; c < kChains; ++c) a[c] = _mm512_set1_ps(2.0f + c);
    for (long i = 0; i < kIterations / 8; ++i)
        for (int c = 0; c < kChains; ++c) a[c] = _mm512_sqrt_ps(a[c]);  // tends to 1, stays finite
    float sum = 0;
    for (int c = 0; c < kChains; ++c) sum += _mm512_reduce_add_ps(a[c]);
    return sum;
}
__attribute__((target("avx2,fma"))) float fma256() {
    __m256 a[kChains];
    for (int c = 0; c < kChains; ++c) a[c] = _mm256_set1_ps(1.0f + c * 1e-3f);
    const __m256 m = _mm256_set1_ps(0.999999f), b = _mm256_set1_ps(1e-6f);
    for (long i = 0; i < kIterations; ++i)
        for (int c = 0; c < kChains; ++c) a[c] = _mm256_fmadd_ps(a[c], m, b);
    float lanes[8], sum = 0;
    for (int c = 0; c < kChains; ++c) {
        _mm256_storeu_ps(lanes, a[c]);
        for (float v : lanes) sum += v;
    }
    return sum;
}
__attribute__((target("avx2,fma"))) float sqrt256() {
    __m256 a[kChains];
    for (int c = 0; c < kChains; ++c) a[c] = _mm256_set1_ps(2.0f + c);
    for (long i = 0; i < kIterations / 8; ++i)
        for (int c = 0; c < kChains; ++c) a[c] = _mm256_sqrt_ps(a[c]);
    float lanes[8], sum = 0;
    for (int c = 0; c < kChains; ++c) {
        _mm256_storeu_ps(lanes, a[c]);
        for (float v : lanes) sum += v;
    }
    return sum;
}
#endif

/// Runs `kernel` on every thread at once; returns the wall time.
template <class Kernel>
double onAllThreads(int threads, Kernel kernel) {
    volatile float sink = 0;
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads)
    {
        const float v = kernel();
#pragma omp critical
        sink = sink + v;
    }
    return seconds(t0);
}

double triadGBps(int threads) {
    const size_t n = size_t(1) << 24;  // 3 x 64 MB: far past any cache
    std::vector<float> a(n), b(n, 1.0f), c(n, 2.0f);
    double best = 1e30;
    for (int rep = 0; rep < 4; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
        for (size_t i = 0; i < n; ++i) a[i] = b[i] + 0.5f * c[i];
        best = std::min(best, seconds(t0));
    }
    volatile float keep = a[n / 2];
    (void)keep;
    return 3.0 * n * sizeof(float) / best * 1e-9;
}

}  // namespace

MachineRates measureMachineRates(int threads) {
    MachineRates r;
    r.threads = threads;
    int lanes = 1;
#ifdef FD_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) {
        r.vectors = "AVX-512", lanes = 16;
        onAllThreads(threads, fma512);  // warm up clocks
        r.gflops = 2.0 * lanes * kChains * kIterations * threads / onAllThreads(threads, fma512) * 1e-9;
        r.gsqrtPerSecond = 1.0 * lanes * kChains * (kIterations / 8) * threads / onAllThreads(threads, sqrt512) * 1e-9;
    } else if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        r.vectors = "AVX2", lanes = 8;
        onAllThreads(threads, fma256);
        r.gflops = 2.0 * lanes * kChains * kIterations * threads / onAllThreads(threads, fma256) * 1e-9;
        r.gsqrtPerSecond = 1.0 * lanes * kChains * (kIterations / 8) * threads / onAllThreads(threads, sqrt256) * 1e-9;
    }
#endif
    if (r.vectors.empty()) r.vectors = "scalar (rates not measured)";
    r.memoryGBps = triadGBps(threads);
    return r;
}

}  // namespace fd::cli
