/* A preload library that counts a whole process's malloc, calloc and realloc calls (its
   own code and every library's) and prints the count at exit, on stderr:
     LD_PRELOAD=build/bench/libfacedrive_malloc_counter.so build/facedrive live ...
   scripts/live_allocations.sh compares runs of different lengths with it. */
#define _GNU_SOURCE
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>

extern void* __libc_malloc(size_t size);
extern void* __libc_calloc(size_t count, size_t size);
extern void* __libc_realloc(void* p, size_t size);

static atomic_long calls;

void* malloc(size_t size) {
    atomic_fetch_add(&calls, 1);
    return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
    atomic_fetch_add(&calls, 1);
    return __libc_calloc(count, size);
}
void* realloc(void* p, size_t size) {
    atomic_fetch_add(&calls, 1);
    return __libc_realloc(p, size);
}

__attribute__((destructor)) static void report(void) { fprintf(stderr, "malloc counter: %ld calls\n", (long)atomic_load(&calls)); }
