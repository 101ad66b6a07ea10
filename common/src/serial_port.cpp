#include "slamnav/common/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace slamnav {
namespace detail {
bool set_any_baud(int fd, int baud);  // serial_baud.cpp
}
namespace {

std::string errno_text() {
  return std::strerror(errno);
}

// Where the kernel interface is emulated without termios2 (qemu-user 7.2 has no TCSETS2, so
// the arm64 tests under qemu), a standard rate is set through termios instead, and a
// pseudo-terminal takes any rate, having none. A real port keeps termios2's answer otherwise.
bool set_baud(int fd, termios& tio, int baud) {
  if (detail::set_any_baud(fd, baud)) return true;
  if (errno != ENOSYS) return false;
  if (const auto constant = standard_baud_constant(baud)) {
    return cfsetispeed(&tio, *constant) == 0 && cfsetospeed(&tio, *constant) == 0 &&
           tcsetattr(fd, TCSANOW, &tio) == 0;
  }
  return is_pseudo_terminal(fd);
}

}  // namespace

std::optional<unsigned> standard_baud_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    default:
      return std::nullopt;
  }
}

bool is_pseudo_terminal(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISCHR(st.st_mode)) return false;
  // Linux's UNIX98 pseudo-terminal followers: majors 136-143 (Documentation/admin-guide/devices).
  const unsigned m = major(st.st_rdev);
  return m >= 136 && m <= 143;
}

void SerialPort::open(const std::string& path, int baud) {
  close();
  if (baud <= 0)
    throw SerialError(path + ": baud rate must be positive, got " + std::to_string(baud));
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throw SerialError(path + ": no such device (is it plugged in?)");
    if (errno == EACCES) {
      throw SerialError(path + ": permission denied (add the user to the 'dialout' group)");
    }
    throw SerialError(path + ": cannot open: " + errno_text());
  }
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    ::close(fd);
    throw SerialError(path + ": not a serial device: " + errno_text());
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &tio) != 0 || !set_baud(fd, tio, baud)) {
    const std::string reason = errno_text();
    ::close(fd);
    throw SerialError(path + ": cannot configure the port at " + std::to_string(baud) +
                      " baud: " + reason);
  }
  fd_ = fd;
  path_ = path;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

size_t SerialPort::read_some(uint8_t* buffer, size_t capacity, int timeout_ms) {
  if (fd_ < 0) throw SerialError("serial port is not open");
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms);
  if (ready < 0) {
    if (errno == EINTR) return 0;
    throw SerialError(path_ + ": poll failed: " + errno_text());
  }
  if (ready == 0) return 0;
  const ssize_t n = ::read(fd_, buffer, capacity);
  if (n > 0) return static_cast<size_t>(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // Readable but nothing to read (or EIO): the device is gone (unplugged, pty closed).
  throw SerialError(path_ + ": device disconnected" + (n < 0 ? ": " + errno_text() : ""));
}

void SerialPort::write_all(const uint8_t* data, size_t size) {
  if (fd_ < 0) throw SerialError("serial port is not open");
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd_, data + written, size - written);
    if (n > 0) {
      written += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd pfd{fd_, POLLOUT, 0};
      if (::poll(&pfd, 1, 100) <= 0) throw SerialError(path_ + ": write timed out");
      continue;
    }
    throw SerialError(path_ + ": write failed: " + errno_text());
  }
}

void SerialPort::flush_input() {
  if (fd_ >= 0) tcflush(fd_, TCIFLUSH);
}

bool SerialPort::set_dtr(bool on) {
  if (fd_ < 0) return false;
  int flag = TIOCM_DTR;
  return ::ioctl(fd_, on ? TIOCMBIS : TIOCMBIC, &flag) == 0;
}

}  // namespace slamnav
