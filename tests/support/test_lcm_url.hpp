#pragma once
// LCM URLs for tests that can run in parallel: each test gets a UDP port nobody holds.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace slamnav::testing {

// A port the kernel just handed out as free, so parallel tests do not share multicast traffic.
inline int free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw std::runtime_error("socket() failed");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    close(fd);
    throw std::runtime_error("cannot bind a UDP port");
  }
  const int port = ntohs(addr.sin_port);
  close(fd);
  return port;
}

// Loopback-only multicast (ttl=0) on a port of this test's own.
inline std::string loopback_lcm_url() {
  return "udpm://239.255.76.67:" + std::to_string(free_udp_port()) + "?ttl=0";
}

}  // namespace slamnav::testing
