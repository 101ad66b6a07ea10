// The fallbacks of SerialPort::open where termios2 is missing (qemu-user): which rates have a
// termios constant, and which devices are pseudo-terminals.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <termios.h>
#include <unistd.h>

#include <cstdlib>

#include "slamnav/common/serial_port.hpp"

namespace slamnav {
namespace {

TEST(SerialPort, StandardRatesHaveTheirTermiosConstantAndOthersNone) {
  EXPECT_EQ(standard_baud_constant(115200), static_cast<unsigned>(B115200));  // the ODrive
  EXPECT_EQ(standard_baud_constant(460800), static_cast<unsigned>(B460800));
  EXPECT_FALSE(standard_baud_constant(256000));  // the RPLIDAR A3
  EXPECT_FALSE(standard_baud_constant(128000));  // the YDLIDAR X4
  EXPECT_FALSE(standard_baud_constant(0));
}

TEST(SerialPort, APseudoTerminalsFollowerIsOneAndOtherFilesAreNot) {
  const int leader = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(leader, 0);
  ASSERT_EQ(grantpt(leader), 0);
  ASSERT_EQ(unlockpt(leader), 0);
  const int follower = ::open(ptsname(leader), O_RDWR | O_NOCTTY);
  ASSERT_GE(follower, 0);
  EXPECT_TRUE(is_pseudo_terminal(follower));
  const int null = ::open("/dev/null", O_RDWR);
  ASSERT_GE(null, 0);
  EXPECT_FALSE(is_pseudo_terminal(null));
  EXPECT_FALSE(is_pseudo_terminal(-1));
  ::close(null);
  ::close(follower);
  ::close(leader);
}

}  // namespace
}  // namespace slamnav
