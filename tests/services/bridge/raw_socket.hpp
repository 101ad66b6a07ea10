#pragma once
// A plain TCP connection for what a well-behaved client would not do: an HTTP request by
// hand, or a WebSocket client that completes its handshake and then never reads.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace slamnav::testing {

class RawSocket {
 public:
  // `receive_buffer`: a small one makes the kernel stop accepting bytes early.
  RawSocket(uint16_t port, int receive_buffer = 0) : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
    if (fd_ < 0) throw std::runtime_error("socket() failed");
    if (receive_buffer > 0)
      setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof(receive_buffer));
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0)
      throw std::runtime_error("cannot connect to port " + std::to_string(port));
  }
  ~RawSocket() { ::close(fd_); }

  void send_all(const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) throw std::runtime_error("send failed");
      done += static_cast<size_t>(n);
    }
  }

  // Reads until `end` has arrived (kept in the result) or the peer closes.
  std::string read_until(const std::string& end) {
    std::string got;
    char c;
    while (got.find(end) == std::string::npos && ::recv(fd_, &c, 1, 0) == 1) got.push_back(c);
    return got;
  }

  std::string read_to_close() {
    std::string got;
    char buffer[4096];
    ssize_t n;
    while ((n = ::recv(fd_, buffer, sizeof(buffer), 0)) > 0)
      got.append(buffer, static_cast<size_t>(n));
    return got;
  }

 private:
  int fd_;
};

// A client's WebSocket text frame: FIN, opcode 1, masked (clients must mask), short length.
inline std::string masked_text_frame(const std::string& text) {
  if (text.size() > 125) throw std::invalid_argument("masked_text_frame: up to 125 bytes");
  const char mask[4] = {0x11, 0x22, 0x33, 0x44};
  std::string frame = {static_cast<char>(0x81), static_cast<char>(0x80 | text.size())};
  frame.append(mask, 4);
  for (size_t i = 0; i < text.size(); ++i) frame.push_back(text[i] ^ mask[i % 4]);
  return frame;
}

}  // namespace slamnav::testing
