#pragma once
// A pseudo-terminal that looks like a USB serial device: the emulator holds the master side
// and a symlink (e.g. /tmp/x/ttyUSB0) points at the slave that a driver opens.
// unplug() makes the device vanish as a USB unplug does; replug() brings a new one back.
#include <cstddef>
#include <cstdint>
#include <string>

namespace slamnav::emulators {

class PseudoTerminal {
 public:
  // Creates the pty and the symlink at `link_path` (replacing an old link there).
  explicit PseudoTerminal(std::string link_path);
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  int master_fd() const { return master_fd_; }
  const std::string& link_path() const { return link_path_; }
  bool plugged() const { return master_fd_ >= 0; }

  // Closes both sides and removes the link: a driver reading the slave gets EIO.
  void unplug();
  // A fresh pty behind the same link.
  void replug();

 private:
  void open_pty();

  std::string link_path_;
  int master_fd_ = -1;
  int slave_fd_ = -1;  // held open so the master does not see EIO before a driver connects
};

// Writes to a non-blocking fd, waiting up to `patience_ms` for a slow reader; what still does
// not fit is lost, as in a UART nobody reads. Returns the bytes written. (Loss a test wants
// comes from fault injection, not from a reader that is merely busy.)
size_t write_patiently(int fd, const uint8_t* data, size_t size, int patience_ms = 20);

}  // namespace slamnav::emulators
