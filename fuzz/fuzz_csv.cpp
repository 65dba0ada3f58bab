// libFuzzer harness: the CSV reader on arbitrary bytes.
#include <cstddef>
#include <cstdint>

#include <facedrive/capture/mocap_csv.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto result = fd::parseMocapCsv(std::string(reinterpret_cast<const char*>(data), size), fd::fuzz::kName);
    fd::fuzz::checkError(result);
    if (result.ok()) fd::fuzz::checkMarkers(*result);
    return 0;
}
