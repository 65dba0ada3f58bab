#include <facedrive/live/udp_socket.h>

#include <poll.h>
#include <unistd.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd::live {
namespace {

Error socketError(const std::string& what) { return makeError(ErrorCode::IoError, what + ": " + std::strerror(errno)); }

sockaddr_in toSockaddr(const UdpAddress& a) {
    sockaddr_in s{};
    s.sin_family = AF_INET;
    s.sin_port = htons(a.port);
    inet_pton(AF_INET, a.host.c_str(), &s.sin_addr);  // checked by parseUdpUrl
    return s;
}

}  // namespace

Result<UdpAddress> parseUdpUrl(const std::string& url, const std::string& option) {
    const std::string scheme = "udp://";
    const auto bad = [&](const std::string& why) { return makeError(ErrorCode::InvalidInput, option + ": " + quote(url) + " " + why + " (udp://HOST:PORT)"); };
    if (url.compare(0, scheme.size(), scheme) != 0) return bad("is not a udp:// address");
    const std::string rest = url.substr(scheme.size());
    const size_t colon = rest.rfind(':');
    if (colon == std::string::npos) return bad("has no port");
    UdpAddress a;
    a.host = rest.substr(0, colon);
    if (a.host == "localhost") a.host = "127.0.0.1";
    in_addr parsed{};
    if (inet_pton(AF_INET, a.host.c_str(), &parsed) != 1) return bad("has no numeric IPv4 host");
    int port = -1;
    if (!parseInt(rest.substr(colon + 1), port) || port < 0 || port > 65535) return bad("has no port from 0 to 65535");
    a.port = static_cast<uint16_t>(port);
    return a;
}

std::string udpUrl(const UdpAddress& a) { return "udp://" + a.host + ":" + std::to_string(a.port); }

Result<UdpReceiver> UdpReceiver::bind(const UdpAddress& address) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) return socketError("socket");
    const sockaddr_in s = toSockaddr(address);
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&s), sizeof s) != 0) {
        Error e = socketError("cannot listen on " + udpUrl(address));
        ::close(fd);
        return e;
    }
    sockaddr_in bound{};
    socklen_t length = sizeof bound;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
    return UdpReceiver(fd, UdpAddress{address.host, ntohs(bound.sin_port)});
}

Result<std::optional<std::span<const uint8_t>>> UdpReceiver::receive(int timeoutMs) {
    using Received = std::optional<std::span<const uint8_t>>;
    pollfd p{m_fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeoutMs);
    if (ready < 0) return errno == EINTR ? Result<Received>(Received()) : Result<Received>(socketError("poll"));
    if (ready == 0) return Received();
    const ssize_t got = ::recv(m_fd, m_buffer.data(), m_buffer.size(), 0);
    if (got < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR || errno == ECONNREFUSED) return Received();
        return socketError("recv");
    }
    return Received(std::span<const uint8_t>(m_buffer.data(), static_cast<size_t>(got)));
}

UdpReceiver::UdpReceiver(UdpReceiver&& other) noexcept : m_fd(other.m_fd), m_bound(std::move(other.m_bound)), m_buffer(std::move(other.m_buffer)) {
    other.m_fd = -1;
}
UdpReceiver::~UdpReceiver() {
    if (m_fd >= 0) ::close(m_fd);
}

Result<UdpSender> UdpSender::connect(const UdpAddress& address) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return socketError("socket");
    const sockaddr_in s = toSockaddr(address);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&s), sizeof s) != 0) {
        Error e = socketError("cannot send to " + udpUrl(address));
        ::close(fd);
        return e;
    }
    return UdpSender(fd);
}

Result<void> UdpSender::send(std::span<const uint8_t> datagram) {
    if (::send(m_fd, datagram.data(), datagram.size(), MSG_DONTWAIT) < 0) return socketError("send");
    return {};
}

UdpSender::UdpSender(UdpSender&& other) noexcept : m_fd(other.m_fd) { other.m_fd = -1; }
UdpSender::~UdpSender() {
    if (m_fd >= 0) ::close(m_fd);
}

}  // namespace fd::live
