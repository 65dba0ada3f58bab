// libFuzzer harness: the live protocol's datagram decoder (what `facedrive live` does with
// every datagram it receives). A frame that decodes must encode and decode back the same.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <facedrive/live/osc_frames.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto frame = fd::live::decodeFrame(data, size);
    if (!frame.ok()) {
        if (frame.error().message.rfind("malformed datagram: ", 0) != 0) fd::fuzz::broken("errors say the datagram is malformed", frame.error().message);
        return 0;
    }
    const std::vector<uint8_t> again = fd::live::encodeFrame(*frame);
    const auto back = fd::live::decodeFrame(again.data(), again.size());
    if (!back.ok() || back->number != frame->number || back->markers.size() != frame->markers.size() || back->skippedMessages != 0)
        fd::fuzz::broken("a decoded frame encodes and decodes back", "");
    for (size_t i = 0; back.ok() && i < frame->markers.size(); ++i) {
        const auto &a = frame->markers[i], &b = back->markers[i];
        const auto same = [](float x, float y) { return x == y || (std::isnan(x) && std::isnan(y)); };
        if (a.label != b.label || !same(a.x, b.x) || !same(a.y, b.y) || !same(a.z, b.z)) fd::fuzz::broken("markers survive a round trip", "");
        if (a.label.size() > fd::live::kMaxLabelBytes) fd::fuzz::broken("labels are at most kMaxLabelBytes", "");
    }
    return 0;
}
