#include <facedrive/live/osc_frames.h>

#include <lo/lo.h>
#include <lo/lo_lowlevel.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace fd::live {
namespace {

constexpr char kFrameAddress[] = "/facedrive/frame";
constexpr char kMarkerAddress[] = "/facedrive/marker";
constexpr char kBundleTag[8] = {'#', 'b', 'u', 'n', 'd', 'l', 'e', '\0'};

uint32_t bigEndian32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]); }

Error malformed(const std::string& what) { return makeError(ErrorCode::InvalidInput, "malformed datagram: " + what); }

/// Reads one OSC message's parts in [at, end), each read checked against the end.
class MessageReader {
public:
    MessageReader(const uint8_t* at, const uint8_t* end) : m_at(at), m_end(end) {}
    /// An OSC string: bytes up to a NUL, NUL-padded to a multiple of 4; its length.
    bool string(const char*& text, size_t& length) {
        const uint8_t* nul = static_cast<const uint8_t*>(std::memchr(m_at, 0, static_cast<size_t>(m_end - m_at)));
        if (!nul) return false;
        length = static_cast<size_t>(nul - m_at);
        const size_t padded = (length / 4 + 1) * 4;
        if (padded > static_cast<size_t>(m_end - m_at)) return false;
        for (size_t i = length; i < padded; ++i)
            if (m_at[i] != 0) return false;
        text = reinterpret_cast<const char*>(m_at);
        m_at += padded;
        return true;
    }
    /// A big-endian 32-bit word.
    bool word(uint32_t& value) {
        if (m_end - m_at < 4) return false;
        value = bigEndian32(m_at);
        m_at += 4;
        return true;
    }
    bool float32(float& value) {
        uint32_t bits = 0;
        if (!word(bits)) return false;
        std::memcpy(&value, &bits, sizeof value);
        return true;
    }
    bool atEnd() const { return m_at == m_end; }

private:
    const uint8_t* m_at;
    const uint8_t* m_end;
};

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
    LiveFrame frame;
    if (auto decoded = decodeFrame(data, size, frame); !decoded) return decoded.error();
    return frame;
}

Result<void> decodeFrame(const uint8_t* data, size_t size, LiveFrame& frame) {
    // The bundle's framing (OSC 1.0): "#bundle\0", an 8-byte time tag, then elements of
    // an int32 size (a multiple of 4) and that many bytes, each a message.
    if (size < 16 || std::memcmp(data, kBundleTag, 8) != 0) return malformed("not an OSC bundle");
    frame.number = 0;
    frame.skippedMessages = 0;
    size_t markers = 0;  // frame.markers' elements in use: reused, not rebuilt
    bool haveNumber = false;
    for (size_t at = 16; at < size;) {
        if (size - at < 4) return malformed("an element size cut short at byte " + std::to_string(at));
        const uint32_t length = bigEndian32(data + at);
        at += 4;
        if (length == 0 || length % 4 != 0 || length > size - at)
            return malformed("an element of " + std::to_string(length) + " bytes at byte " + std::to_string(at - 4) + " (" + std::to_string(size - at) +
                             " left)");
        if (data[at] == '#') return malformed("a nested bundle at byte " + std::to_string(at));
        MessageReader message(data + at, data + at + length);
        at += length;
        const char *path = nullptr, *types = nullptr;
        size_t pathLength = 0, typesLength = 0;
        if (!message.string(path, pathLength) || path[0] != '/' || !message.string(types, typesLength) || types[0] != ',') {
            ++frame.skippedMessages;  // not a message, or one without type tags
            continue;
        }
        if (std::strcmp(path, kFrameAddress) == 0 && std::strcmp(types, ",i") == 0) {
            uint32_t number = 0;
            if (!message.word(number) || !message.atEnd()) {
                ++frame.skippedMessages;
                continue;
            }
            if (haveNumber) return malformed("two frame messages in one bundle");
            frame.number = static_cast<int32_t>(number);
            haveNumber = true;
        } else if (std::strcmp(path, kMarkerAddress) == 0 && std::strcmp(types, ",sfff") == 0) {
            const char* label = nullptr;
            size_t labelLength = 0;
            float x = 0, y = 0, z = 0;
            if (!message.string(label, labelLength) || !message.float32(x) || !message.float32(y) || !message.float32(z) || !message.atEnd() ||
                labelLength > kMaxLabelBytes) {
                ++frame.skippedMessages;
                continue;
            }
            if (markers == frame.markers.size()) frame.markers.emplace_back();
            LiveMarker& m = frame.markers[markers++];
            m.label.assign(label, labelLength);
            m.x = x, m.y = y, m.z = z;
        } else {
            ++frame.skippedMessages;
        }
    }
    frame.markers.resize(markers);
    if (!haveNumber) return malformed("no " + std::string(kFrameAddress) + " message");
    return {};
}

}  // namespace fd::live
