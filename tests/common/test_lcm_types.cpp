// Encode/decode round trips of the generated message types, built with the project's
// optimisation flags: guards against LCM 1.3.1's aliasing casts being optimised away.
#include <gtest/gtest.h>

#include <vector>

#include "slamnav/laser_scan_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace {
template <class Msg>
Msg round_trip(const Msg& in) {
  std::vector<uint8_t> buf(static_cast<size_t>(in.getEncodedSize()));
  EXPECT_EQ(in.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  Msg out{};
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return out;
}
}  // namespace

TEST(LcmTypes, DoublesSurviveARoundTrip) {
  slamnav::wheel_odometry_t m{};
  m.utime = 123456789;
  m.x = 0.0038396385403739646;
  m.y = -1.5;
  m.theta = 3.0;
  m.left_distance = 12.25;
  m.omega = -0.125;
  const auto back = round_trip(m);
  EXPECT_EQ(back.utime, m.utime);
  EXPECT_DOUBLE_EQ(back.x, m.x);
  EXPECT_DOUBLE_EQ(back.y, m.y);
  EXPECT_DOUBLE_EQ(back.theta, m.theta);
  EXPECT_DOUBLE_EQ(back.left_distance, m.left_distance);
  EXPECT_DOUBLE_EQ(back.omega, m.omega);
}

TEST(LcmTypes, FloatArraysSurviveARoundTrip) {
  slamnav::laser_scan_t s{};
  s.scan_duration = 0.1f;
  s.sensor_theta = 0.25;
  s.nsamples = 3;
  s.ranges = {1.0f, 2.5f, 3.25f};
  s.angles = {-0.5f, 0.0f, 0.5f};
  s.quality = {1, 2, 3};
  const auto back = round_trip(s);
  EXPECT_FLOAT_EQ(back.scan_duration, 0.1f);
  EXPECT_DOUBLE_EQ(back.sensor_theta, 0.25);
  EXPECT_EQ(back.ranges, s.ranges);
  EXPECT_EQ(back.angles, s.angles);
}
