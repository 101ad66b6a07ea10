// Arbitrary baud rates (the RPLIDAR A3's 256000 has no Bnnn constant) through termios2.
// Kept apart: <asm/termbits.h> cannot be included together with <termios.h>.
#include <asm/termbits.h>
#include <sys/ioctl.h>

namespace slamnav::detail {

bool set_any_baud(int fd, int baud) {
  struct termios2 tio {};
  if (ioctl(fd, TCGETS2, &tio) != 0) return false;
  tio.c_cflag &= ~CBAUD;
  tio.c_cflag |= BOTHER;
  tio.c_ispeed = static_cast<speed_t>(baud);
  tio.c_ospeed = static_cast<speed_t>(baud);
  return ioctl(fd, TCSETS2, &tio) == 0;
}

}  // namespace slamnav::detail
