// libFuzzer harness: the PC2 point cache reader.
#include <cstddef>
#include <cstdint>

#include <facedrive/io/point_cache.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto cache = fd::parsePointCache(std::string(reinterpret_cast<const char*>(data), size), fd::fuzz::kName);
    fd::fuzz::checkError(cache);
    if (!cache.ok()) return 0;
    for (const auto& s : cache->samples)
        if (s.size() != static_cast<size_t>(cache->pointCount) * 3) fd::fuzz::broken("3 floats per point in every sample", "");
    return 0;
}
