#pragma once
/// \file machine_rates.h
/// What this CPU can do, measured on the spot for the benchmark's roofline: peak
/// single-precision FMA and square-root throughput on all threads (the widest vectors
/// the CPU has: AVX-512, else AVX2) and sustained memory bandwidth (STREAM triad).

#include <string>

namespace fd::cli {

struct MachineRates {
    std::string vectors;  ///< "AVX-512", "AVX2" or "scalar"
    int threads = 0;
    double gflops = 0;  ///< FMA counted as 2 floating-point operations
    double gsqrtPerSecond = 0;
    double memoryGBps = 0;  ///< triad bytes (2 reads, 1 write) per second
};

/// Takes about half a second.
MachineRates measureMachineRates(int threads);

}  // namespace fd::cli
