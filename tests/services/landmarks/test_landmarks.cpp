// Corner extraction on synthetic scans, association, filter consistency, resampling and
// copy-on-write maps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landmarks/corner_extractor.hpp"
#include "landmarks/fastslam.hpp"
#include "landmarks/simple_slam.hpp"
#include "sim/ideal_scan.hpp"
#include "sim/world.hpp"
#include "slamnav/common/resampling.hpp"

namespace slamnav::landmarks {
namespace {

LaserScan scan_of(const sim::World& world, const Pose2& pose, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  return sim::ideal_scan(world, pose, 650, noise, rng);
}

sim::World room() {
  sim::World w;
  w.wall(-2.0, -1.5, 2.0, -1.5);
  w.wall(2.0, -1.5, 2.0, 1.5);
  w.wall(2.0, 1.5, -2.0, 1.5);
  w.wall(-2.0, 1.5, -2.0, -1.5);
  return w;
}

TEST(CornerExtractor, FindsTheFourCornersOfARoomWithinNoise) {
  const Pose2 pose(0.3, -0.2, 0.4);
  const auto extraction =
      CornerExtractor(ExtractionConfig{}).extract(scan_of(room(), pose, 0.005, 1));
  ASSERT_EQ(extraction.corners.size(), 4u);
  for (const Eigen::Vector2d& truth : {Eigen::Vector2d(2, 1.5), Eigen::Vector2d(-2, 1.5),
                                       Eigen::Vector2d(-2, -1.5), Eigen::Vector2d(2, -1.5)}) {
    const Eigen::Vector2d in_robot = pose.inverse().transform(truth);
    double nearest = 1e9;
    for (const auto& c : extraction.corner_points)
      nearest = std::min(nearest, (c - in_robot).norm());
    EXPECT_LT(nearest, 0.02) << truth.transpose();
  }
  for (size_t i = 0; i < extraction.corners.size(); ++i) {
    EXPECT_NEAR(extraction.corners[i].range, extraction.corner_points[i].norm(), 1e-12);
  }
}

TEST(CornerExtractor, AStraightWallHasNoCornerAndShortBitsNoSegment) {
  sim::World w;
  w.wall(2.0, -10.0, 2.0, 10.0);
  const auto wall = CornerExtractor(ExtractionConfig{}).extract(scan_of(w, Pose2(), 0.005, 2));
  EXPECT_TRUE(wall.corners.empty());
  EXPECT_GE(wall.segments.size(), 1u);
  sim::World pole;
  pole.circles.push_back({{1.5, 0.0}, 0.03});  // a chair leg: no segment, no corner
  const auto bits = CornerExtractor(ExtractionConfig{}).extract(scan_of(pole, Pose2(), 0.005, 3));
  EXPECT_TRUE(bits.segments.empty());
  EXPECT_TRUE(bits.corners.empty());
}

TEST(CornerExtractor, SpikesOnlyWhenAskedFor) {
  sim::World pole = room();
  pole.circles.push_back({{1.0, 0.3}, 0.01});  // a thin pole in the middle of the room
  ExtractionConfig c;
  const auto off = CornerExtractor(c).extract(scan_of(pole, Pose2(), 0.0, 4));
  c.spikes = true;
  const auto on = CornerExtractor(c).extract(scan_of(pole, Pose2(), 0.0, 4));
  EXPECT_GT(on.corners.size(), off.corners.size());
}

Observation observe(const Pose2& pose, const Eigen::Vector2d& l, std::mt19937* rng = nullptr) {
  const Predicted p = predict_observation(pose, l);
  Observation o;
  o.covariance = Eigen::Vector2d(0.02 * 0.02, 0.01 * 0.01).asDiagonal();
  o.range = p.z.x();
  o.bearing = p.z.y();
  if (rng) {
    std::normal_distribution<double> g(0.0, 1.0);
    o.range += 0.02 * g(*rng);
    o.bearing += 0.01 * g(*rng);
  }
  return o;
}

TEST(FastSlam, AssociationPicksTheLikelierOfTwoCloseLandmarks) {
  FilterConfig c;
  c.particles = 1;
  FastSlam f(c, 1);
  f.on_odometry(Pose2());
  // Two landmarks 0.3 m apart, both seen once.
  f.update({observe(Pose2(), {3.0, 0.0}), observe(Pose2(), {3.0, 0.3})});
  ASSERT_EQ(f.landmarks().size(), 2u);
  const int a = f.landmarks()[0].id, b = f.landmarks()[1].id;
  const auto near_a = f.update({observe(Pose2(), {3.0, 0.05})});
  EXPECT_EQ(near_a.associations[0], a);
  const auto near_b = f.update({observe(Pose2(), {3.02, 0.26})});
  EXPECT_EQ(near_b.associations[0], b);
  const auto far = f.update({observe(Pose2(), {5.0, -2.0})});
  EXPECT_NE(far.associations[0], a);
  EXPECT_NE(far.associations[0], b);
  EXPECT_EQ(f.landmarks().size(), 3u);
}

// A robot drives a loop among 8 landmarks with 5 % odometry error; returns the pose errors
// and whether each was inside 3 sigma of the reported covariance.
struct RunStats {
  double mean_error = 0.0;
  double inside_3_sigma = 0.0;
};
RunStats simulated_run(const std::string& method, int particles, unsigned seed,
                       double odometry_error = 0.05) {
  FilterConfig c;
  c.method = method;
  c.particles = particles;
  c.seed = static_cast<int>(seed);
  c.motion.sigma_per_m = odometry_error;
  auto slam = make_landmark_slam(c);
  const std::vector<Eigen::Vector2d> marks = {{3, 0},  {3, 3},   {0, 3},  {-3, 3},
                                              {-3, 0}, {-3, -3}, {0, -3}, {3, -3}};
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Pose2 truth(0.0, -1.5, 0.0), odometry;
  slam->on_odometry(odometry);
  RunStats s;
  int steps = 0, inside = 0;
  for (int i = 0; i < 300; ++i) {
    const Pose2 step(0.05, 0.0, 2.0 * M_PI / 300 * 1.0);
    truth = truth * step;
    const double turn_error = 0.2 * odometry_error * g(rng);  // drawn one by one: see fastslam.cpp
    const double travel_error = odometry_error * g(rng);
    odometry = odometry * Pose2(step.x * (1.0 + travel_error), 0.0, step.theta + turn_error);
    slam->on_odometry(odometry);
    std::vector<Observation> obs;
    for (const auto& m : marks) {
      if ((m - truth.translation()).norm() < 4.0) obs.push_back(observe(truth, m, &rng));
    }
    const Estimate e = slam->update(obs);
    // The map frame is the start: compare with the truth relative to where it started.
    const Pose2 rel = Pose2(0.0, -1.5, 0.0).inverse() * truth;
    const double err = (e.pose.translation() - rel.translation()).norm();
    s.mean_error += err;
    const double sigma = std::sqrt(std::max(1e-12, e.covariance(0, 0) + e.covariance(1, 1)));
    inside += err <= 3.0 * sigma + 0.01;  // 1 cm for the landmark maps' own spread
    ++steps;
  }
  s.mean_error /= steps;
  s.inside_3_sigma = static_cast<double>(inside) / steps;
  return s;
}

TEST(FastSlam, WithKnownIdentitiesParticlesAreStillWeightedByHowWellTheyFit) {
  FilterConfig c;
  c.method = "fastslam1";
  c.particles = 2;
  c.association = "known";
  c.neff_threshold = 0.0;  // never resample: the weights stay to be read
  c.motion.sigma_base = 0.0;
  c.motion.sigma_per_m = 0.0;
  FastSlam f(c, 1);
  f.on_odometry(Pose2());
  Observation first = observe(Pose2(), {3.0, 0.5});
  first.id = 7;
  f.update({first});
  f.particles()[1].pose = Pose2(0.3, 0.0, 0.0);  // this one's pose disagrees with its map
  f.on_odometry(Pose2());
  f.update({first});
  EXPECT_GT(f.particles()[0].log_weight, f.particles()[1].log_weight + 1.0);
}

// FastSLAM's covariance is the particles' spread, which particle depletion narrows while the
// shared map drifts (Bailey et al. 2006): 100 particles keep it honest on this loop, 30 do not
// (docs/landmarks.md), so the share is over seeds, not one run.
TEST(FastSlam, ErrorsStayInsideThreeSigmaMostOfTheTimeWithEnoughParticles) {
  double inside = 0.0, error = 0.0;
  const int seeds = 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunStats s = simulated_run("fastslam2", 100, static_cast<unsigned>(seed));
    inside += s.inside_3_sigma / seeds;
    error += s.mean_error / seeds;
  }
  EXPECT_LT(error, 0.06);
  EXPECT_GT(inside, 0.8);
}

TEST(FastSlam, VersionTwoBeatsVersionOneAtEqualParticles) {
  // Poor odometry (15 %): the motion model alone scatters particles widely.
  for (const int n : {5, 10, 20, 50}) {
    double one = 0.0, two = 0.0;
    for (unsigned seed = 1; seed <= 5; ++seed) {
      one += simulated_run("fastslam1", n, seed, 0.15).mean_error;
      two += simulated_run("fastslam2", n, seed, 0.15).mean_error;
    }
    std::printf("%d particles: fastslam1 %.4f fastslam2 %.4f\n", n, one / 5, two / 5);
    EXPECT_LT(two, one);
  }
}

TEST(Resampling, KeepsTheCountAndFavoursHeavyParticles) {
  const std::vector<double> w = {0.7, 0.1, 0.1, 0.1};
  std::mt19937 rng(3);
  for (const bool low_variance : {false, true}) {
    int heavy = 0, total = 0;
    for (int r = 0; r < 500; ++r) {
      const auto k = low_variance ? resample_low_variance(w, rng) : resample_multinomial(w, rng);
      ASSERT_EQ(k.size(), w.size());
      for (const size_t i : k) heavy += i == 0, ++total;
    }
    EXPECT_NEAR(static_cast<double>(heavy) / total, 0.7, 0.05)
        << (low_variance ? "low variance" : "multinomial");
  }
  EXPECT_NEAR(effective_sample_size({0.25, 0.25, 0.25, 0.25}), 4.0, 1e-12);
  EXPECT_NEAR(effective_sample_size({1.0, 0.0, 0.0, 0.0}), 1.0, 1e-12);
}

TEST(FastSlam, MapsAreSharedUntilWrittenAndNotAfter) {
  Particle a;
  a.own_map().push_back(std::make_shared<Landmark>());
  Particle b = a;  // as a resample copies
  EXPECT_EQ(a.map.get(), b.map.get());
  auto changed = std::make_shared<Landmark>(*(*b.map)[0]);
  changed->mean = {1.0, 2.0};
  b.own_map()[0] = changed;
  EXPECT_NE(a.map.get(), b.map.get());
  EXPECT_EQ((*a.map)[0]->mean, Eigen::Vector2d::Zero());
  EXPECT_EQ((*b.map)[0]->mean, Eigen::Vector2d(1.0, 2.0));
}

TEST(FastSlam, NeffResamplingOnlyWhenTheWeightsDegenerate) {
  FilterConfig c;
  c.particles = 10;
  FastSlam f(c, 2);
  for (auto& p : f.particles()) p.log_weight = 0.0;
  EXPECT_FALSE(f.resample());
  f.particles()[0].log_weight = 50.0;  // one particle holds nearly all the weight
  EXPECT_TRUE(f.resample());
  EXPECT_EQ(f.particles().size(), 10u);
}

TEST(SimpleSlam, CorrectsByTheMeanOffsetOfMatchedLandmarks) {
  FilterConfig c;
  SimpleSlam s(c);
  s.on_odometry(Pose2());
  s.update({observe(Pose2(), {2.0, 0.0}), observe(Pose2(), {0.0, 2.0})});
  // Odometry says 1 m forward; the robot went 1.1 m: both landmarks seem 0.1 m nearer.
  s.on_odometry(Pose2(1.0, 0.0, 0.0));
  const auto e = s.update(
      {observe(Pose2(1.1, 0.0, 0.0), {2.0, 0.0}), observe(Pose2(1.1, 0.0, 0.0), {0.0, 2.0})});
  EXPECT_NEAR(e.pose.x, 1.1, 1e-9);
  EXPECT_NEAR(e.pose.y, 0.0, 1e-9);
  EXPECT_EQ(e.associations[0], 0);
  EXPECT_EQ(e.associations[1], 1);
  // Farther than 20 cm from every landmark: a new one, fixed from now on.
  const auto far = s.update({observe(Pose2(1.1, 0.0, 0.0), {3.0, 1.0})});
  EXPECT_EQ(far.associations[0], 2);
  EXPECT_EQ(s.landmarks().size(), 3u);
}

TEST(LandmarkSlam, UnknownMethodIsRefused) {
  FilterConfig c;
  c.method = "ekf";
  EXPECT_THROW(make_landmark_slam(c), std::invalid_argument);
}

}  // namespace
}  // namespace slamnav::landmarks
