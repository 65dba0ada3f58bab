#include <facedrive/live/osc_weights.h>

#include <cstring>

#include <facedrive/live/udp_socket.h>

namespace fd::live {
namespace {

void appendWord(std::vector<uint8_t>& out, uint32_t value) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

/// An OSC string: its bytes and one to four NULs, to a multiple of 4.
void appendString(std::vector<uint8_t>& out, const std::string& text) {
    out.insert(out.end(), text.begin(), text.end());
    out.resize(out.size() + 4 - text.size() % 4, 0);
}

void writeWord(uint8_t* at, uint32_t value) {
    for (int i = 0; i < 4; ++i) at[i] = static_cast<uint8_t>(value >> (24 - 8 * i));
}

constexpr size_t kFrameNumberOffset = 16 + 4 + 20 + 4;  // after the bundle header, the element size, "/facedrive/frame" and ",i"

}  // namespace

Result<WeightsEncoder> WeightsEncoder::create(const std::vector<std::string>& names) {
    WeightsEncoder encoder;
    std::vector<uint8_t>& out = encoder.m_datagram;
    const char bundle[8] = {'#', 'b', 'u', 'n', 'd', 'l', 'e', '\0'};
    out.insert(out.end(), bundle, bundle + 8);
    appendWord(out, 0), appendWord(out, 1);  // the time tag "immediately"
    std::vector<uint8_t> message;
    auto element = [&] {
        appendWord(out, static_cast<uint32_t>(message.size()));
        out.insert(out.end(), message.begin(), message.end());
        message.clear();
    };
    appendString(message, "/facedrive/frame"), appendString(message, ",i"), appendWord(message, 0);
    element();
    for (const std::string& name : names) {
        if (name.find('\0') != std::string::npos) return makeError(ErrorCode::InvalidInput, "--send-weights: a shape name holds a NUL byte");
        appendString(message, "/facedrive/weight"), appendString(message, ",sf"), appendString(message, name);
        encoder.m_weightOffsets.push_back(out.size() + 4 + message.size());
        appendWord(message, 0);
        element();
    }
    if (out.size() > kMaxUdpPayloadBytes)
        return makeError(ErrorCode::InvalidInput, "--send-weights: the weights of " + std::to_string(names.size()) + " shapes take " +
                                                      std::to_string(out.size()) + " bytes, more than one datagram holds (" +
                                                      std::to_string(kMaxUdpPayloadBytes) + ")");
    return encoder;
}

std::span<const uint8_t> WeightsEncoder::encode(int32_t frameNumber, std::span<const float> weights) {
    writeWord(m_datagram.data() + kFrameNumberOffset, static_cast<uint32_t>(frameNumber));
    for (size_t k = 0; k < m_weightOffsets.size(); ++k) {
        const float weight = k < weights.size() ? weights[k] : 0.0f;
        uint32_t bits = 0;
        std::memcpy(&bits, &weight, sizeof bits);
        writeWord(m_datagram.data() + m_weightOffsets[k], bits);
    }
    return m_datagram;
}

}  // namespace fd::live
