// libFuzzer harness: the live protocol's datagram decoder (what `facedrive live` does with
// every datagram it receives). A frame that decodes must encode and decode back the same,
// and hold exactly the markers liblo's own message decoder finds in it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <lo/lo.h>
#include <lo/lo_lowlevel.h>

#include <facedrive/live/osc_frames.h>
#include "fuzz_invariants.h"

namespace {

uint32_t bigEndian32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]); }

/// The markers liblo decodes from the bundle's elements (its framing already checked).
std::vector<fd::live::LiveMarker> markersByLiblo(const uint8_t* data, size_t size) {
    std::vector<fd::live::LiveMarker> markers;
    for (size_t at = 16; at + 4 <= size;) {
        const uint32_t length = bigEndian32(data + at);
        at += 4;
        std::vector<uint8_t> element(data + at, data + at + length);
        at += length;
        int result = 0;
        std::unique_ptr<void, void (*)(void*)> message(lo_message_deserialise(element.data(), element.size(), &result),
                                                       [](void* m) { lo_message_free(static_cast<lo_message>(m)); });
        if (!message) continue;
        const char* types = lo_message_get_types(static_cast<lo_message>(message.get()));
        if (std::strcmp(reinterpret_cast<const char*>(element.data()), "/facedrive/marker") != 0 || !types || std::strcmp(types, "sfff") != 0) continue;
        lo_arg** argv = lo_message_get_argv(static_cast<lo_message>(message.get()));
        const char* label = static_cast<const char*>(static_cast<const void*>(argv[0]));
        if (std::strlen(label) > fd::live::kMaxLabelBytes) continue;
        float xyz[3];
        for (int c = 0; c < 3; ++c) std::memcpy(&xyz[c], static_cast<const void*>(argv[1 + c]), sizeof(float));
        markers.push_back({label, xyz[0], xyz[1], xyz[2]});
    }
    return markers;
}

bool same(float x, float y) { return x == y || (std::isnan(x) && std::isnan(y)); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto frame = fd::live::decodeFrame(data, size);
    if (!frame.ok()) {
        if (frame.error().message.rfind("malformed datagram: ", 0) != 0) fd::fuzz::broken("errors say the datagram is malformed", frame.error().message);
        return 0;
    }
    const auto byLiblo = markersByLiblo(data, size);
    if (byLiblo.size() != frame->markers.size()) fd::fuzz::broken("the decoder finds the markers liblo finds", "");
    for (size_t i = 0; i < byLiblo.size() && i < frame->markers.size(); ++i) {
        const auto &a = frame->markers[i], &b = byLiblo[i];
        if (a.label != b.label || !same(a.x, b.x) || !same(a.y, b.y) || !same(a.z, b.z)) fd::fuzz::broken("markers decode as liblo decodes them", "");
    }
    const std::vector<uint8_t> again = fd::live::encodeFrame(*frame);
    const auto back = fd::live::decodeFrame(again.data(), again.size());
    if (!back.ok() || back->number != frame->number || back->markers.size() != frame->markers.size() || back->skippedMessages != 0)
        fd::fuzz::broken("a decoded frame encodes and decodes back", "");
    for (size_t i = 0; back.ok() && i < frame->markers.size(); ++i) {
        const auto &a = frame->markers[i], &b = back->markers[i];
        if (a.label != b.label || !same(a.x, b.x) || !same(a.y, b.y) || !same(a.z, b.z)) fd::fuzz::broken("markers survive a round trip", "");
        if (a.label.size() > fd::live::kMaxLabelBytes) fd::fuzz::broken("labels are at most kMaxLabelBytes", "");
    }
    return 0;
}
