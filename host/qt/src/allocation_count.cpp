// The executable's malloc, calloc and realloc: glibc's own, counted inside CountAllocations
// scopes (operator new, Eigen and every library allocate through them).
#include "allocation_count.h"

#include <atomic>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
}

namespace fd::qt {
namespace {
thread_local int openScopes = 0;  // the executable's own TLS: no allocation to reach it
std::atomic<uint64_t> counted{0};
inline void note() {
    if (openScopes > 0) counted.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

CountAllocations::CountAllocations() { ++openScopes; }
CountAllocations::~CountAllocations() { --openScopes; }
PauseCounting::PauseCounting() : m_saved(openScopes) { openScopes = 0; }
PauseCounting::~PauseCounting() { openScopes = m_saved; }
uint64_t countedAllocations() { return counted.load(); }

}  // namespace fd::qt

#if !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer's own malloc stays in charge: nothing is counted then
extern "C" {
void* malloc(std::size_t size) {
    fd::qt::note();
    return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
    fd::qt::note();
    return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
    fd::qt::note();
    return __libc_realloc(p, size);
}
}
#endif
