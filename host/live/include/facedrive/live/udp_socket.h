#pragma once
/// \file udp_socket.h
/// Plain UDP datagrams for the live path: a non-blocking receiver bound to one address
/// and a sender, addressed as `udp://HOST:PORT` (a numeric IPv4 host or `localhost`).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <facedrive/core/result.h>

namespace fd::live {

struct UdpAddress {
    std::string host;  ///< dotted IPv4
    uint16_t port = 0;
};

/// Parses `udp://HOST:PORT`; the error names the option and what is wrong.
Result<UdpAddress> parseUdpUrl(const std::string& url, const std::string& option);

/// "udp://127.0.0.1:9000".
std::string udpUrl(const UdpAddress& address);

/// Datagrams larger than this are truncated by the receiver (and then fail to decode).
constexpr size_t kMaxDatagramBytes = 65536;
/// The largest datagram UDP over IPv4 can send.
constexpr size_t kMaxUdpPayloadBytes = 65507;

class UdpReceiver {
public:
    /// Binds `address` (port 0: one the system chooses, see boundAddress()).
    static Result<UdpReceiver> bind(const UdpAddress& address);

    /// Waits up to `timeoutMs` (0: not at all) for a datagram; nothing when none came.
    /// The bytes (at most kMaxDatagramBytes) live in the receiver until the next call.
    Result<std::optional<std::span<const uint8_t>>> receive(int timeoutMs);

    UdpAddress boundAddress() const { return m_bound; }

    UdpReceiver(UdpReceiver&& other) noexcept;
    UdpReceiver& operator=(UdpReceiver&&) = delete;
    ~UdpReceiver();

private:
    UdpReceiver(int fd, UdpAddress bound) : m_fd(fd), m_bound(std::move(bound)), m_buffer(kMaxDatagramBytes) {}
    int m_fd = -1;
    UdpAddress m_bound;
    std::vector<uint8_t> m_buffer;  // allocated once: receiving allocates nothing
};

class UdpSender {
public:
    static Result<UdpSender> connect(const UdpAddress& address);
    /// Sends one datagram without waiting; a refused or full socket is an error (the caller may go on).
    Result<void> send(std::span<const uint8_t> datagram);

    UdpSender(UdpSender&& other) noexcept;
    UdpSender& operator=(UdpSender&&) = delete;
    ~UdpSender();

private:
    explicit UdpSender(int fd) : m_fd(fd) {}
    int m_fd = -1;
};

}  // namespace fd::live
