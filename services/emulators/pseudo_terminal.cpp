#include "pseudo_terminal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace slamnav::emulators {

PseudoTerminal::PseudoTerminal(std::string link_path) : link_path_(std::move(link_path)) {
  open_pty();
}

PseudoTerminal::~PseudoTerminal() {
  unplug();
}

void PseudoTerminal::open_pty() {
  char slave_name[256] = {0};
  if (openpty(&master_fd_, &slave_fd_, slave_name, nullptr, nullptr) != 0) {
    throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
  }
  // Raw from the start: a cooked slave would echo the emulator's answers back to it.
  termios tio{};
  tcgetattr(slave_fd_, &tio);
  cfmakeraw(&tio);
  tcsetattr(slave_fd_, TCSANOW, &tio);
  fcntl(master_fd_, F_SETFL, fcntl(master_fd_, F_GETFL) | O_NONBLOCK);
  fcntl(master_fd_, F_SETFD, FD_CLOEXEC);
  fcntl(slave_fd_, F_SETFD, FD_CLOEXEC);
  ::unlink(link_path_.c_str());
  if (::symlink(slave_name, link_path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    unplug();
    throw std::runtime_error("cannot create " + link_path_ + ": " + reason);
  }
}

void PseudoTerminal::unplug() {
  if (master_fd_ < 0) return;
  ::unlink(link_path_.c_str());
  ::close(slave_fd_);
  ::close(master_fd_);
  master_fd_ = -1;
  slave_fd_ = -1;
}

size_t write_patiently(int fd, const uint8_t* data, size_t size, int patience_ms) {
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd, data + written, size - written);
    if (n > 0) {
      written += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) break;
    pollfd pfd{fd, POLLOUT, 0};
    if (::poll(&pfd, 1, patience_ms) <= 0) break;
  }
  return written;
}

void PseudoTerminal::replug() {
  if (master_fd_ >= 0) return;
  open_pty();
}

}  // namespace slamnav::emulators
