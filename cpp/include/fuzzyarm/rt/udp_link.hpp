// A UDP socket on the loopback interface for the realtime link (POSIX): bound to a port of
// 127.0.0.1, non-blocking, connected to its peer once the peer is known, so the kernel drops
// datagrams from anyone else. Each call is one system call, noexcept and allocation-free.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>

#include "../core/result.hpp"
#include "periodic_loop.hpp"

namespace fuzzyarm {
namespace rt {

class UdpLink {
 public:
  UdpLink() = default;
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;
  UdpLink(UdpLink&& o) noexcept : fd_(o.fd_), port_(o.port_) { o.fd_ = -1; }
  ~UdpLink() {
    if (fd_ >= 0) ::close(fd_);
  }

  // Bound to 127.0.0.1:port (0: a free port, see port()).
  static Result<UdpLink> bind_loopback(int port) noexcept {
    if (port < 0 || port > 65535)
      return Error::make(ErrorKind::invalid_value, "port must be in [0, 65535], got ", port);
    UdpLink link;
    link.fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (link.fd_ < 0)
      return Error::make(ErrorKind::system_call, "socket(AF_INET, SOCK_DGRAM): ", std::strerror(errno));
    sockaddr_in a = loopback(port);
    if (::bind(link.fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) != 0)
      return Error::make(ErrorKind::system_call, "bind(127.0.0.1:", port, "): ", std::strerror(errno));
    socklen_t len = sizeof(a);
    ::getsockname(link.fd_, reinterpret_cast<sockaddr*>(&a), &len);
    link.port_ = ntohs(a.sin_port);
    return link;
  }

  int port() const noexcept { return port_; }

  // From now on, datagrams go to 127.0.0.1:port and only its datagrams are received.
  Status connect_to(int port) noexcept {
    const sockaddr_in a = loopback(port);
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) != 0)
      return Error::make(ErrorKind::system_call, "connect(127.0.0.1:", port, "): ", std::strerror(errno));
    return Status::success();
  }

  // One datagram to the connected peer; false when the kernel refused it (ECONNREFUSED: the
  // peer's port is closed, i.e. the peer process is gone).
  bool send(const unsigned char* data, std::size_t size) noexcept {
    return ::send(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL) == static_cast<ssize_t>(size);
  }

  // One waiting datagram into `buffer` (truncated to `capacity`: then its size is > capacity);
  // -1 when none waits. `from_port`, when given, gets the sender's port.
  long receive(unsigned char* buffer, std::size_t capacity, int* from_port = nullptr) noexcept {
    sockaddr_in a{};
    socklen_t len = sizeof(a);
    // MSG_TRUNC: the datagram's real size, so an oversized packet is seen as the wrong size.
    const ssize_t n =
        ::recvfrom(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&a), &len);
    if (n < 0) return -1;
    if (from_port) *from_port = ntohs(a.sin_port);
    return static_cast<long>(n);
  }

  // Waits until a datagram waits or the absolute CLOCK_MONOTONIC `deadline` passes; true if one
  // waits. After a signal (EINTR) it waits again, to the same deadline.
  bool wait_until(Nanoseconds deadline) noexcept {
    for (;;) {
      const Nanoseconds left = deadline - monotonic_now();
      if (left <= 0) return readable_now();
      const timespec timeout = to_timespec(left);
      pollfd p{fd_, POLLIN, 0};
      const int rc = ::ppoll(&p, 1, &timeout, nullptr);
      if (rc < 0 && errno == EINTR) continue;
      return rc > 0 && (p.revents & POLLIN);
    }
  }

  bool readable_now() noexcept {
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, 0) > 0 && (p.revents & POLLIN);
  }

 private:
  static sockaddr_in loopback(int port) noexcept {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
  }

  int fd_ = -1;
  int port_ = 0;
};

}  // namespace rt
}  // namespace fuzzyarm
