#pragma once
/// \file allocation_count.h
/// Counts the heap allocations made inside facedrive's per-frame calls (solve, update,
/// record, draw) on the thread that makes them, and nowhere else: Qt allocates every frame,
/// facedrive must not. The executable's malloc, calloc and realloc count while a scope is
/// open on their thread.
#include <cstdint>

namespace fd::qt {

/// While alive, allocations on this thread are counted.
class CountAllocations {
public:
    CountAllocations();
    ~CountAllocations();
    CountAllocations(const CountAllocations&) = delete;
    CountAllocations& operator=(const CountAllocations&) = delete;
};

/// While alive, this thread's allocations are not counted (a call into the Vulkan driver
/// or a layer, which allocate as they record: theirs, not facedrive's).
class PauseCounting {
public:
    PauseCounting();
    ~PauseCounting();
    PauseCounting(const PauseCounting&) = delete;
    PauseCounting& operator=(const PauseCounting&) = delete;

private:
    int m_saved;
};

/// Allocations counted so far, on every thread.
uint64_t countedAllocations();

}  // namespace fd::qt
