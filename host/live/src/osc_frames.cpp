#include <facedrive/live/osc_frames.h>

#include <lo/lo.h>
#include <lo/lo_lowlevel.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace fd::live {
namespace {

constexpr char kFrameAddress[] = "/facedrive/frame";
constexpr char kMarkerAddress[] = "/facedrive/marker";
constexpr char kBundleTag[8] = {'#', 'b', 'u', 'n', 'd', 'l', 'e', '\0'};

uint32_t bigEndian32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]); }

struct MessageDeleter {
    void operator()(void* m) const { lo_message_free(static_cast<lo_message>(m)); }
};

Error malformed(const std::string& what) { return makeError(ErrorCode::InvalidInput, "malformed datagram: " + what); }

// liblo's arguments are 4-byte aligned in the message, its lo_arg union wants 8: read
// them as bytes, not through the union.
template <class T>
T argument(lo_arg* arg) {
    T value;
    std::memcpy(&value, static_cast<const void*>(arg), sizeof value);
    return value;
}
const char* stringArgument(lo_arg* arg) { return static_cast<const char*>(static_cast<const void*>(arg)); }

}  // namespace

std::vector<uint8_t> encodeFrame(const LiveFrame& frame) {
    lo_bundle bundle = lo_bundle_new(LO_TT_IMMEDIATE);
    lo_message number = lo_message_new();
    lo_message_add_int32(number, frame.number);
    lo_bundle_add_message(bundle, kFrameAddress, number);
    for (const LiveMarker& m : frame.markers) {
        lo_message marker = lo_message_new();
        lo_message_add_string(marker, m.label.c_str());
        lo_message_add_float(marker, m.x);
        lo_message_add_float(marker, m.y);
        lo_message_add_float(marker, m.z);
        lo_bundle_add_message(bundle, kMarkerAddress, marker);
    }
    size_t size = 0;
    void* bytes = lo_bundle_serialise(bundle, nullptr, &size);
    std::vector<uint8_t> out(static_cast<const uint8_t*>(bytes), static_cast<const uint8_t*>(bytes) + size);
    std::free(bytes);
    lo_bundle_free_recursive(bundle);
    return out;
}

Result<LiveFrame> decodeFrame(const uint8_t* data, size_t size) {
    // The bundle's framing (OSC 1.0): "#bundle\0", an 8-byte time tag, then elements of
    // an int32 size (a multiple of 4) and that many bytes; liblo decodes each message.
    if (size < 16 || std::memcmp(data, kBundleTag, 8) != 0) return malformed("not an OSC bundle");
    LiveFrame frame;
    bool haveNumber = false;
    std::vector<uint8_t> element;  // liblo decodes from a buffer it may reorder in place
    for (size_t at = 16; at < size;) {
        if (size - at < 4) return malformed("an element size cut short at byte " + std::to_string(at));
        const uint32_t length = bigEndian32(data + at);
        at += 4;
        if (length == 0 || length % 4 != 0 || length > size - at)
            return malformed("an element of " + std::to_string(length) + " bytes at byte " + std::to_string(at - 4) + " (" + std::to_string(size - at) + " left)");
        if (data[at] == '#') return malformed("a nested bundle at byte " + std::to_string(at));
        element.assign(data + at, data + at + length);
        at += length;
        int result = 0;
        std::unique_ptr<void, MessageDeleter> message(lo_message_deserialise(element.data(), element.size(), &result));
        if (!message) {
            ++frame.skippedMessages;
            continue;
        }
        const char* path = reinterpret_cast<const char*>(element.data());  // deserialise checked the terminated path
        const char* types = lo_message_get_types(message.get());
        lo_arg** argv = lo_message_get_argv(message.get());
        if (std::strcmp(path, kFrameAddress) == 0 && types && std::strcmp(types, "i") == 0) {
            if (haveNumber) return malformed("two frame messages in one bundle");
            frame.number = argument<int32_t>(argv[0]);
            haveNumber = true;
        } else if (std::strcmp(path, kMarkerAddress) == 0 && types && std::strcmp(types, "sfff") == 0 &&
                   std::strlen(stringArgument(argv[0])) <= kMaxLabelBytes) {
            frame.markers.push_back({stringArgument(argv[0]), argument<float>(argv[1]), argument<float>(argv[2]), argument<float>(argv[3])});
        } else {
            ++frame.skippedMessages;
        }
    }
    if (!haveNumber) return malformed("no " + std::string(kFrameAddress) + " message");
    return frame;
}

}  // namespace fd::live
