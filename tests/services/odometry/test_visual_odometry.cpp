// Visual odometry on the simulated depth camera's frames (services/sim/depth_camera.hpp): the
// increments against the true motion, the covariance against the errors, and the frames it
// must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "odometry/visual_odometry.hpp"
#include "sim/depth_camera.hpp"
#include "sim/world.hpp"
#include "slamnav/common/depth_image.hpp"

namespace {

using slamnav::DepthImage;
using slamnav::Pose2;
using slamnav::odometry::VisualIncrement;
using slamnav::odometry::VisualOdometry;
using slamnav::odometry::VisualOdometryConfig;
using slamnav::sim::DepthCamera;
using slamnav::sim::DepthCameraConfig;
using slamnav::sim::World;

constexpr int64_t kFrameUs = 100'000;

VisualOdometryConfig enabled() {
  VisualOdometryConfig c;
  c.enabled = true;
  return c;
}

struct Drive {
  std::vector<Pose2> truth;               // at each frame
  std::vector<VisualIncrement> measured;  // from a keyframe to a later frame
};

size_t frame_index(int64_t utime) {
  return static_cast<size_t>((utime - 1'000'000) / kFrameUs);
}

constexpr double kBodyRadius = 0.25;  // m: the camera's blind zone (0.3 m) is inside the body

// The camera's frames along an arc at v (m/s) and omega (rad/s) from `start`, at 10 Hz, up to
// where the robot's body would touch something.
Drive drive(const World& world, Pose2 start, double v, double omega, int frames, VisualOdometry& vo,
            int seed = 1) {
  DepthCameraConfig camera;
  camera.enabled = true;
  DepthCamera cam(camera, seed);
  Drive d;
  Pose2 pose = start;
  for (int i = 0; i < frames && world.clearance(pose.translation()) > kBodyRadius; ++i) {
    DepthImage frame;
    const int64_t utime = 1'000'000 + i * kFrameUs;
    EXPECT_TRUE(cam.sample(utime, world, pose, nullptr, frame));
    d.truth.push_back(pose);
    if (const auto inc = vo.add(frame).increment) d.measured.push_back(*inc);
    pose = pose *
           Pose2(v * 0.1 * std::cos(omega * 0.05), v * 0.1 * std::sin(omega * 0.05), omega * 0.1);
  }
  return d;
}

Pose2 true_increment(const Drive& d, size_t k) {
  const VisualIncrement& m = d.measured[k];
  return d.truth[frame_index(m.from_utime)].inverse() * d.truth[frame_index(m.to_utime)];
}

TEST(VisualOdometry, ARobotMotionSeenThroughAnyMountComesBackAsThatMotionOnTheFloor) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    DepthImage f;
    f.mount_x = 0.3 * u(rng);
    f.mount_y = 0.2 * u(rng);
    f.mount_z = 0.5 + 0.3 * u(rng);
    f.mount_yaw = 3.0 * u(rng);
    f.mount_pitch = 0.6 * u(rng);
    const Eigen::Isometry3d mount = slamnav::optical_to_robot(f);
    const Pose2 motion(0.2 * u(rng), 0.2 * u(rng), 0.5 * u(rng));
    Eigen::Isometry3d robot = Eigen::Isometry3d::Identity();
    robot.translation() = Eigen::Vector3d(motion.x, motion.y, 0.0);
    robot.linear() = Eigen::AngleAxisd(motion.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // The optical frame after the motion, in the optical frame before it.
    const Eigen::Isometry3d optical = mount.inverse() * robot * mount;
    const auto planar = slamnav::odometry::planar_motion(optical, mount);
    ASSERT_NEAR(planar.motion.x, motion.x, 1e-9) << trial;
    ASSERT_NEAR(planar.motion.y, motion.y, 1e-9) << trial;
    ASSERT_NEAR(planar.motion.theta, motion.theta, 1e-9) << trial;
    ASSERT_NEAR(planar.height_change, 0.0, 1e-9) << trial;
    ASSERT_NEAR(planar.tilt, 0.0, 1e-6) << trial;
  }
}

struct Arc {
  Pose2 start;
  double v, omega;
};

// Errors of the increments against the truth, over the planar directions each one sees.
struct Score {
  int frames = 0, increments = 0;
  int covered = 0;  // frame steps inside an increment
  Eigen::Vector3i seen = Eigen::Vector3i::Zero();
  Eigen::Vector3d rms = Eigen::Vector3d::Zero(), worst = Eigen::Vector3d::Zero();
  double turn_nees = 0.0;  // the turn's squared error over its variance, mean: 1 if honest
};

constexpr double kSeenSigma = 0.05;  // m or rad

Score score(const World& world, const std::vector<Arc>& arcs, int frames_per_arc = 40) {
  Score s;
  Eigen::Vector3d sq = Eigen::Vector3d::Zero();
  for (const Arc& arc : arcs) {
    VisualOdometry vo(enabled());
    const Drive d = drive(world, arc.start, arc.v, arc.omega, frames_per_arc, vo);
    s.frames += static_cast<int>(d.truth.size()) - 1;
    for (size_t k = 0; k < d.measured.size(); ++k) {
      const Pose2 t = true_increment(d, k);
      const Pose2& m = d.measured[k].motion;
      const Eigen::Matrix3d& cov = d.measured[k].covariance;
      const Eigen::Vector3d e(m.x - t.x, m.y - t.y, slamnav::wrap_angle(m.theta - t.theta));
      for (int i = 0; i < 3; ++i) {
        if (std::sqrt(cov(i, i)) > kSeenSigma) continue;
        sq(i) += e(i) * e(i);
        s.worst(i) = std::max(s.worst(i), std::abs(e(i)));
        ++s.seen(i);
      }
      s.turn_nees += e.z() * e.z() / cov(2, 2);
      ++s.increments;
      s.covered += static_cast<int>(frame_index(d.measured[k].to_utime) -
                                    frame_index(d.measured[k].from_utime));
    }
  }
  for (int i = 0; i < 3; ++i) s.rms(i) = s.seen(i) ? std::sqrt(sq(i) / s.seen(i)) : 0.0;
  s.turn_nees /= std::max(1, s.increments);
  std::printf(
      "%s: %d increments over %d of %d frame steps, seen %d %d %d, rms %.4f m %.4f m %.5f rad, "
      "worst %.4f %.4f %.4f, turn NEES %.2f\n",
      world.name.c_str(), s.increments, s.covered, s.frames, s.seen(0), s.seen(1), s.seen(2),
      s.rms(0), s.rms(1), s.rms(2), s.worst(0), s.worst(1), s.worst(2), s.turn_nees);
  return s;
}

// Increments cover most of the drive; where a direction is seen its errors are millimetres and
// milliradians (an increment moves 0.1 m or turns 0.1 rad), and the turn's sigma is not much
// narrower than its errors (a filter would refuse good turns or believe wrong ones).
void expect_accurate(const Score& s) {
  EXPECT_GE(s.covered, 0.8 * s.frames);
  EXPECT_GE(s.seen(2), 0.4 * s.increments) << "the turn is seen in about half of them";
  EXPECT_LT(s.rms(0), 0.003);
  EXPECT_LT(s.rms(1), 0.003);
  EXPECT_LT(s.rms(2), 0.004);
  EXPECT_LT(s.worst(2), 0.02);
  EXPECT_LT(s.turn_nees, 2.0);
}

TEST(VisualOdometry, DrivingArcsInTheFurnitureRoomTheIncrementsAreTheTrueMotionWithinTheirSigmas) {
  expect_accurate(score(slamnav::sim::furniture_room_world(), {{{1.5, 1.5, 0.0}, 0.3, 0.3},
                                                               {{4.5, 3.0, 3.0}, 0.4, -0.5},
                                                               {{3.0, 2.5, 1.5}, 0.0, 0.8},
                                                               {{1.0, 4.0, -0.7}, 0.25, 0.0}}));
}

// The office's rooms are larger: walls 3-4 m away, where the depth's noise is 2-3 cm, give
// turns off by up to 0.1 rad that the covariance does not own up to (docs/odometry.md); the
// fusion's gate against the gyro is what keeps them out there.
TEST(VisualOdometry, DrivingArcsInTheSmallRoomAlike) {
  expect_accurate(score(
      slamnav::sim::small_room_world(),
      {{{1.0, 1.0, 0.0}, 0.3, 0.2}, {{5.0, 3.0, 3.5}, 0.3, -0.3}, {{2.0, 3.0, 0.0}, 0.0, -0.6}}));
}

TEST(VisualOdometry, InACorridorTheTurnIsSeenAndTheDistanceAlongItIsNot) {
  const World corridor = slamnav::sim::corridor_world();
  VisualOdometry vo(enabled());
  const Drive d = drive(corridor, {10.0, 1.0, 0.0}, 0.4, 0.0, 30, vo);
  // The distance is not seen, so keyframes move on by time (keyframe_period): 3 s, 2 increments.
  ASSERT_EQ(d.measured.size(), 2u);
  for (size_t k = 0; k < d.measured.size(); ++k) {
    const Eigen::Matrix3d& cov = d.measured[k].covariance;
    EXPECT_GT(std::sqrt(cov(0, 0)), 0.5) << "the walls say nothing of the distance along them";
    EXPECT_LT(std::sqrt(cov(2, 2)), 0.005);
    EXPECT_NEAR(d.measured[k].motion.theta, 0.0, 0.003);
  }
}

TEST(VisualOdometry, ANewCameraAGapOrTimeGoingBackStartsAgainWithoutAnIncrement) {
  const World room = slamnav::sim::furniture_room_world();
  const DepthImage frame = DepthCamera({}, 1).render(room, {1.5, 1.5, 0.0}, nullptr);
  auto at = [&](int64_t utime) {
    DepthImage f = frame;
    f.utime = utime;
    return f;
  };
  VisualOdometryConfig every_frame = enabled();
  every_frame.keyframe_distance = 0.0;  // each frame ends an increment and is the next keyframe
  VisualOdometry vo(every_frame);
  EXPECT_FALSE(vo.add(at(1'000'000)).increment);
  const auto still = vo.add(at(1'100'000));
  ASSERT_TRUE(still.increment);
  EXPECT_NEAR(still.increment->motion.x, 0.0, 1e-3);
  EXPECT_NEAR(still.increment->motion.theta, 0.0, 1e-3);
  EXPECT_EQ(still.increment->from_utime, 1'000'000);
  EXPECT_EQ(still.keyframe_utime, 1'100'000);
  EXPECT_FALSE(vo.add(at(2'000'000)).increment) << "0.9 s after the last frame";
  EXPECT_FALSE(vo.add(at(1'900'000)).increment) << "time went back";
  DepthImage other = at(2'000'000);
  other.mount_pitch += 0.1;
  EXPECT_FALSE(vo.add(other).increment) << "another mount";
  const auto back = vo.add(at(2'100'000));
  EXPECT_FALSE(back.increment) << "and back to the first";
  EXPECT_EQ(back.keyframe_utime, 2'100'000);
  EXPECT_TRUE(vo.add(at(2'200'000)).increment);
  EXPECT_EQ(vo.counts().restarts, 4);
  EXPECT_EQ(vo.counts().increments, 2);
}

TEST(VisualOdometry, FramesBetweenKeyframesKeepTheKeyframeUntilTheRobotMovedFarEnough) {
  const World room = slamnav::sim::furniture_room_world();
  VisualOdometry vo(enabled());
  const Drive d = drive(room, {1.5, 1.5, 0.0}, 0.3, 0.0, 20, vo);
  ASSERT_GE(d.measured.size(), 4u);
  for (const auto& m : d.measured) {
    const double moved =
        0.03 * static_cast<double>(frame_index(m.to_utime) - frame_index(m.from_utime));
    EXPECT_GE(moved, 0.1 - 1e-9) << "a keyframe every 0.1 m";
    EXPECT_LT(moved, 0.1 + 0.03 + 1e-9);
  }
  for (size_t k = 1; k < d.measured.size(); ++k)
    EXPECT_EQ(d.measured[k].from_utime, d.measured[k - 1].to_utime) << "one chain";
}

TEST(VisualOdometry, AMotionOffTheFloorPlaneIsRefused) {
  const World room = slamnav::sim::furniture_room_world();
  DepthCameraConfig level, tipped;
  tipped.mount_pitch = level.mount_pitch + 0.06;  // the camera nodded: the robot cannot
  DepthImage a = DepthCamera(level, 1).render(room, {1.5, 1.5, 0.0}, nullptr);
  DepthImage b = DepthCamera(tipped, 1).render(room, {1.5, 1.5, 0.0}, nullptr);
  a.utime = 1'000'000;
  b.utime = 1'100'000;
  b.mount_pitch = a.mount_pitch;  // as the camera's mount says
  VisualOdometry vo(enabled());
  vo.add(a);
  EXPECT_FALSE(vo.add(b).increment);
  EXPECT_EQ(vo.counts().off_plane, 1);
}

}  // namespace
