// libFuzzer harness: the rig JSON reader.
#include <cstddef>
#include <cstdint>

#include <facedrive/io/rig_file.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto rig = fd::parseRigFile(std::string(reinterpret_cast<const char*>(data), size), fd::fuzz::kName);
    fd::fuzz::checkError(rig);
    if (!rig.ok()) return 0;
    for (const auto& f : rig->features)
        if (f.vertex < 0 || f.name.empty()) fd::fuzz::broken("named features on non-negative vertices", f.name);
    if (rig->alpha && !(*rig->alpha >= 0 && *rig->alpha <= 1)) fd::fuzz::broken("alpha in [0, 1]", std::to_string(*rig->alpha));
    return 0;
}
