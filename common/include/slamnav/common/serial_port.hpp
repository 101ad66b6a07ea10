#pragma once
// A raw 8N1 serial port over termios (USB adapters, and the emulators' pseudo-terminals).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "slamnav/common/device_error.hpp"

namespace slamnav {

// Opening or using the port failed; the message names the device and the reason.
class SerialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The termios speed constant (Bnnn) of a standard baud rate; nullopt for others (256000).
std::optional<unsigned> standard_baud_constant(int baud);
// A pseudo-terminal's follower side (an emulator's device): it has no line speed.
bool is_pseudo_terminal(int fd);

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort() { close(); }
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens non-blocking, raw, at `baud`. Throws SerialError: a missing device, a permission
  // problem (with the dialout hint) and an unsupported baud rate each say so.
  void open(const std::string& path, int baud);
  void close();
  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }

  // Reads what is available, waiting at most timeout_ms for the first byte. Returns the byte
  // count (0 on timeout). Throws SerialError when the device went away.
  size_t read_some(uint8_t* buffer, size_t capacity, int timeout_ms);
  // Writes everything or throws SerialError.
  void write_all(const uint8_t* data, size_t size);
  void write_all(const std::string& text) {
    write_all(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  }
  // Discards unread input.
  void flush_input();
  // Sets the DTR line. Returns false where the device has none (a pseudo-terminal).
  bool set_dtr(bool on);

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace slamnav
