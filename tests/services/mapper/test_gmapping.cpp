// GMapping's pieces against what they must do: the copy-on-write grid keeps particles apart,
// the hill climb finds the pose a scan was taken at, the proposal's Gaussian, the filter's
// resampling, determinism by seed, and a loop closed by the filter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "mapper/gmapping.hpp"
#include "scan_fixtures.hpp"

namespace slamnav::mapper {
namespace {

using slamnav::testing::scan_of;
using slamnav::testing::test_room;

std::vector<Eigen::Vector2d> points_of(const LaserScan& scan) {
  OdometryBuffer none;
  MapperConfig config;
  config.deskew = false;
  return scan_points(scan, none, config);
}

RangeScan range_scan_at(const sim::World& world, const Pose2& pose, const GmappingConfig& g) {
  const LaserScan scan = scan_of(world, pose);
  return make_range_scan(scan.sensor_pose.translation(), points_of(scan), 0.05, g);
}

TEST(PatchGrid, ACopySharesItsPatchesUntilOneOfThemWrites) {
  PatchGrid a(0.05, GmappingConfig().occupied_share);
  a.hit({3, 4}, {0.17, 0.22});
  PatchGrid b = a;
  EXPECT_EQ(b.find({3, 4})->hits, 1);
  b.hit({3, 4}, {0.17, 0.22});
  b.visit({-100, 50});
  EXPECT_EQ(a.find({3, 4})->hits, 1) << "the copy's write reached the original";
  EXPECT_EQ(b.find({3, 4})->hits, 2);
  EXPECT_EQ(a.find({-100, 50}), nullptr);
  EXPECT_EQ(b.find({-100, 50})->visits, 1);
}

// The bits a kernel reads are the share test of the counts, for every cell and any run of
// cells across patch edges, after counts saturate (halved) and in a copy written apart.
TEST(PatchGrid, TheOccupancyBitsAreTheShareTestOfEveryCell) {
  const double share = 0.25;  // a hit in four visits: cells on both sides of the share
  PatchGrid a(0.05, share);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cell(-20, 20), hit_one_in(0, 3);
  const auto write = [&](PatchGrid& g, int n) {
    for (int k = 0; k < n; ++k) {
      const Cell c{cell(rng), cell(rng)};
      if (hit_one_in(rng) == 0) {
        g.hit(c, g.center_of(c));
      } else {
        g.visit(c);
      }
    }
  };
  write(a, 600000);  // ~370 counts a cell: past the 255 at which counts are halved
  PatchGrid b = a;
  write(b, 20000);
  const auto occupied = [share](const HitCell* c) {
    return c != nullptr && c->visits > 0 && c->hits > share * c->visits;
  };
  const auto not_free = [share](const HitCell* c) {
    return c != nullptr && c->visits > 0 && !(c->hits < share * c->visits);
  };
  std::uniform_int_distribution<int> start(-30, 25), width(1, 21);
  int set_bits = 0, clear_bits = 0;
  for (const PatchGrid* g : {&a, &b}) {
    PatchGrid::Reader reader(*g);
    for (int k = 0; k < 3000; ++k) {
      const int row = start(rng), col0 = start(rng), w = width(rng);
      const uint32_t occ = reader.occupied_bits(row, col0, w);
      const uint32_t blocked = reader.not_free_bits(row, col0, w);
      for (int i = 0; i < w; ++i) {
        const HitCell* c = g->find({col0 + i, row});
        ASSERT_EQ(((occ >> i) & 1u) != 0, occupied(c)) << row << " " << col0 + i;
        ASSERT_EQ(((blocked >> i) & 1u) != 0, not_free(c)) << row << " " << col0 + i;
        (occupied(c) ? set_bits : clear_bits) += 1;
      }
      ASSERT_EQ(occ >> w, 0u) << "bits beyond the run";
      ASSERT_EQ(blocked >> w, 0u);
    }
  }
  EXPECT_GT(set_bits, 1000) << "some cells should be occupied";
  EXPECT_GT(clear_bits, 1000) << "some cells should not be";
}

TEST(PatchGrid, KeepsTheMeanBeamEndOfACell) {
  PatchGrid g(0.05, GmappingConfig().occupied_share);
  const Cell c = g.cell_of({1.01, -2.02});
  g.hit(c, {1.01, -2.02});
  g.hit(c, {1.03, -2.04});
  const Eigen::Vector2d mean = g.mean_of(c, *g.find(c));
  EXPECT_NEAR(mean.x(), 1.02, 2e-4);
  EXPECT_NEAR(mean.y(), -2.03, 2e-4);
  EXPECT_DOUBLE_EQ(g.find(c)->occupancy(), 1.0);
}

TEST(PatchGrid, FarAndNonFiniteCellsStayWithinTheClamp) {
  PatchGrid g(0.05, GmappingConfig().occupied_share);
  const Cell far = g.cell_of({1e12, -1e12});
  const Cell nan = g.cell_of({NAN, 0.0});
  EXPECT_EQ(far.col, 1 << 29);
  EXPECT_EQ(far.row, -(1 << 29));
  EXPECT_EQ(nan.col, 1 << 29);
}

// The directory spans at most kMaxChunks: a cell kilometres from the rest is left out, not
// given a directory of gigabytes; cells within the span are still written.
TEST(PatchGrid, ACellBeyondWhatTheDirectoryMayHoldIsLeftOut) {
  PatchGrid g(0.05, GmappingConfig().occupied_share);
  g.hit(g.cell_of({0.0, 0.0}), {0.0, 0.0});
  const size_t one_chunk = g.shared_memory_bytes();
  const Cell far = g.cell_of({1e6, 1e6});
  EXPECT_FALSE(g.can_hold(far));
  g.hit(far, {1e6, 1e6});
  g.visit(far);
  EXPECT_EQ(g.find(far), nullptr);
  EXPECT_EQ(g.shared_memory_bytes(), one_chunk);
  const Cell near = g.cell_of({300.0, -300.0});
  EXPECT_TRUE(g.can_hold(near));
  g.hit(near, {300.0, -300.0});
  ASSERT_NE(g.find(near), nullptr);
  EXPECT_EQ(g.find(near)->hits, 1);
}

// The test room drawn into a fresh grid from `at`, and the scan taken there.
struct RoomSeen {
  GmappingConfig g;
  PatchGrid grid{0.05, g.occupied_share};
  RangeScan scan;
};
RoomSeen room_seen_from(const Pose2& at) {
  RoomSeen r;
  const auto world = test_room();
  register_scan(r.grid, at, range_scan_at(world, at, r.g));
  r.scan = range_scan_at(world, at, r.g);
  return r;
}

TEST(ShareTest, AnswersAsTheShareOfHitsDoesForEveryCount) {
  for (const double share : {0.0, 0.1, 0.25, 1.0 / 3.0, 0.5, 0.9, 1.0}) {
    const ShareTest test(share);
    for (int visits = 0; visits <= 255; ++visits) {
      for (int hits = 0; hits <= visits; ++hits) {
        HitCell c;
        c.visits = static_cast<uint8_t>(visits);
        c.hits = static_cast<uint8_t>(hits);
        ASSERT_EQ(test.occupied(c), visits > 0 && hits > share * visits) << share << " " << hits;
        ASSERT_EQ(test.free(c), hits < share * visits) << share << " " << hits << "/" << visits;
      }
    }
  }
}

TEST(PatchGrid, AWriterIntoACopyLeavesTheOriginalAsItWas) {
  PatchGrid a(0.05, GmappingConfig().occupied_share);
  for (int col = -40; col < 40; ++col) a.hit({col, 3}, {col * 0.05 + 0.01, 0.16});
  PatchGrid b = a;
  PatchGrid::Writer into_b(b);
  for (int col = -40; col < 40; ++col) {
    into_b.visit({col, 3});
    into_b.hit({col, 4}, {col * 0.05 + 0.01, 0.21});
  }
  for (int col = -40; col < 40; ++col) {
    ASSERT_EQ(a.find({col, 3})->visits, 1) << col;
    ASSERT_TRUE(a.find({col, 4}) == nullptr || a.find({col, 4})->visits == 0) << col;
    ASSERT_EQ(b.find({col, 3})->visits, 2) << col;
    ASSERT_EQ(b.find({col, 4})->hits, 1) << col;
  }
}

// The likelihood field as its definition reads, cell by cell through find(): the nearest mean
// beam end in the kernel, in an occupied cell whose cell before it (towards the sensor) is not
// known to be occupied.
BeamFit fit_by_definition(const PatchGrid& grid, const Pose2& pose, const RangeScan& scan,
                          const GmappingConfig& g) {
  BeamFit fit;
  const double share = g.occupied_share;
  for (size_t i : scan.scored) {
    const Eigen::Vector2d end = pose.transform(scan.ends[i]);
    const Cell hit = grid.cell_of(end);
    const Cell free = grid.cell_of(pose.transform(scan.before[i]));
    double best = -1.0;
    for (int dr = -g.kernel_size; dr <= g.kernel_size; ++dr) {
      for (int dc = -g.kernel_size; dc <= g.kernel_size; ++dc) {
        const Cell c{hit.col + dc, hit.row + dr};
        const HitCell* cell = grid.find(c);
        if (cell == nullptr || !(cell->visits > 0 && cell->hits > share * cell->visits)) continue;
        const HitCell* before = grid.find({c.col + free.col - hit.col, c.row + free.row - hit.row});
        if (before != nullptr && before->visits > 0 && !(before->hits < share * before->visits))
          continue;
        const double d2 = (end - grid.mean_of(c, *cell)).squaredNorm();
        if (best < 0.0 || d2 < best) best = d2;
      }
    }
    ++fit.beams;
    if (best < 0.0) {
      fit.log_likelihood += g.miss_log_likelihood;
      continue;
    }
    ++fit.hits;
    fit.score += std::exp(-0.5 * best / (g.score_sigma * g.score_sigma));
    fit.log_likelihood += -0.5 * best / (g.likelihood_sigma * g.likelihood_sigma);
  }
  return fit;
}

// Kernels inside one patch are read by offset, the others cell by cell: at poses all over a
// drawn room (patch edges everywhere), both agree with the definition.
TEST(GmappingMatcher, TheFitIsTheLikelihoodFieldsDefinitionEverywhere) {
  GmappingConfig g;
  const auto world = test_room();
  PatchGrid grid(0.05, GmappingConfig().occupied_share);
  for (const Pose2& at : {Pose2(0.3, -0.2, 0.1), Pose2(-0.6, 0.4, 1.2), Pose2(0.9, 0.7, -2.0)})
    register_scan(grid, at, range_scan_at(world, at, g));
  const RangeScan scan = range_scan_at(world, Pose2(0.3, -0.2, 0.1), g);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-0.4, 0.4), turn(-0.3, 0.3);
  int hits = 0;
  for (int k = 0; k < 200; ++k) {
    const Pose2 pose(0.3 + xy(rng), -0.2 + xy(rng), 0.1 + turn(rng));
    const BeamFit fit = fit_beams(grid, pose, scan, g);
    const BeamFit truth = fit_by_definition(grid, pose, scan, g);
    ASSERT_EQ(fit.hits, truth.hits) << k;
    ASSERT_EQ(fit.beams, truth.beams);
    ASSERT_DOUBLE_EQ(fit.score, truth.score) << k;
    ASSERT_DOUBLE_EQ(fit.log_likelihood, truth.log_likelihood) << k;
    hits += fit.hits;
  }
  EXPECT_GT(hits, 200 * 20) << "the poses should find walls";
}

// The climb does not score again the pose it stepped from: every pose it lists must carry the
// likelihood that pose has.
TEST(GmappingMatcher, EveryTriedPoseCarriesItsOwnLikelihood) {
  const auto [g, grid, scan] = room_seen_from(Pose2(0.3, -0.2, 0.1));
  size_t tried = 0;
  for (const Pose2& start : {Pose2(0.42, -0.2, 0.1), Pose2(0.3, -0.31, 0.16)}) {
    const Climb climb = hill_climb(grid, start, scan, g);
    for (const auto& t : climb.tried)
      ASSERT_EQ(t.log_likelihood, fit_beams(grid, t.pose, scan, g).log_likelihood);
    tried += climb.tried.size();
  }
  EXPECT_GT(tried, 2 * 31u) << "each climb moves at least once before its five halvings";
}

TEST(GmappingMatcher, HillClimbFindsThePoseTheScanWasTakenAt) {
  const Pose2 truth(0.3, -0.2, 0.1);
  const auto [g, grid, scan] = room_seen_from(truth);
  for (const Pose2& off :
       {Pose2(0.08, 0.0, 0.0), Pose2(0.0, -0.07, 0.03), Pose2(-0.05, 0.05, -0.05)}) {
    const Pose2 start(truth.x + off.x, truth.y + off.y, truth.theta + off.theta);
    const Climb climb = hill_climb(grid, start, scan, g);
    EXPECT_NEAR(climb.pose.x, truth.x, 0.01);
    EXPECT_NEAR(climb.pose.y, truth.y, 0.01);
    EXPECT_NEAR(climb.pose.theta, truth.theta, 0.01);
    EXPECT_GT(climb.fit.hits, 0.9 * climb.fit.beams);
  }
}

// In the ring's corridor, where beams reach 10 m: a turn 0.28 rad further than the draw
// throws every far beam off the map.
TEST(GmappingMatcher, TheRecoverySearchFindsAPoseBeyondTheClimbsReach) {
  GmappingConfig g;
  const auto world = testing::ring_world();
  PatchGrid grid(0.05, GmappingConfig().occupied_share);
  const Pose2 truth(-3.0, -5.0, 0.1);
  register_scan(grid, truth, range_scan_at(world, truth, g));
  const RangeScan scan = range_scan_at(world, truth, g);
  const Pose2 start(truth.x + 0.25, truth.y - 0.25, truth.theta + 0.28);
  const Climb plain = hill_climb(grid, start, scan, g);
  ASSERT_GT(std::abs(plain.pose.theta - truth.theta), 0.05) << "within the climb's own reach";
  g.recovery = true;
  const Climb recovered = climb_with_recovery(grid, start, scan, g);
  EXPECT_NEAR(recovered.pose.x, truth.x, 0.02);
  EXPECT_NEAR(recovered.pose.y, truth.y, 0.02);
  EXPECT_NEAR(recovered.pose.theta, truth.theta, 0.01);
}

TEST(GmappingMatcher, TheProposalIsTheGaussianOfTheTriedPosesAroundTheBest) {
  GmappingConfig g;
  Climb climb;
  climb.pose = Pose2(1.0, 2.0, 0.5);
  // Equal likelihood at the best and at +-2 cm in x: the mean stays, the x variance is
  // (2 * 0.02^2) / 3; a pose beyond the window counts for nothing.
  climb.tried = {{Pose2(1.0, 2.0, 0.5), -10.0},
                 {Pose2(1.02, 2.0, 0.5), -10.0},
                 {Pose2(0.98, 2.0, 0.5), -10.0},
                 {Pose2(1.5, 2.0, 0.5), 0.0}};
  const Eigen::Vector3d broad(100.0, 100.0, 100.0);
  const Proposal p = improved_proposal(climb, Pose2(), climb.pose, broad, g);
  EXPECT_NEAR(p.mean.x, 1.0, 1e-9);
  EXPECT_NEAR(p.covariance(0, 0), 2.0 * 0.02 * 0.02 / 3.0, 1e-6);
  EXPECT_NEAR(p.covariance(1, 1), 0.0, 1e-12);
  EXPECT_NEAR(p.log_weight, -10.0, 1e-3);
  // A pose twice as likely (log 2 more) pulls the mean towards it.
  climb.tried[1].log_likelihood += std::log(2.0);
  const Proposal q = improved_proposal(climb, Pose2(), climb.pose, broad, g);
  EXPECT_NEAR(q.mean.x, 1.0 + 0.02 * (2.0 - 1.0) / 4.0, 1e-6);
}

TEST(GmappingMatcher, TheMotionModelPullsTheProposalTowardsWhereOdometryPutsIt) {
  GmappingConfig g;
  Climb climb;
  climb.pose = Pose2(0.0, 0.0, 0.0);
  climb.tried = {{Pose2(0.0, 0.0, 0.0), -10.0}, {Pose2(0.02, 0.0, 0.0), -10.0}};
  const Proposal p = improved_proposal(climb, Pose2(), Pose2(0.02, 0.0, 0.0),
                                       Eigen::Vector3d(0.01, 0.01, 0.01), g);
  EXPECT_GT(p.mean.x, 0.015);
}

MapperConfig filter_config(int particles = 30, int seed = 1) {
  MapperConfig c;
  c.gmapping.particles = particles;
  c.gmapping.seed = seed;
  return c;
}

TEST(Gmapping, DrawsItsParticlesApartAndResamplingBringsThemTogether) {
  const auto world = testing::ring_world();
  const auto truth = testing::ring_path();
  const auto odometry = testing::odometry_of(truth, 0.02);
  GmappingMapper filter(filter_config());
  const auto spread = [&filter] {
    double worst = 0.0;
    const auto poses = filter.particle_poses();
    for (const auto& p : poses)
      worst = std::max(worst, (p.translation() - poses.front().translation()).norm());
    return worst;
  };
  long resamples = 0;
  int diverse_after_update = 0, uniform_after_resample = 0, fewer_after_resample = 0;
  for (size_t i = 0; i < 120; ++i) {
    testing::drive(filter, world, truth, odometry, i, i + 1);
    if (filter.filter_counts().resamples > resamples) {
      resamples = filter.filter_counts().resamples;
      const auto w = filter.particle_weights();
      const bool uniform =
          std::all_of(w.begin(), w.end(), [&](double v) { return std::abs(v - 1.0 / 30) < 1e-12; });
      uniform_after_resample += uniform;
      // A resample copies the likely particles over the unlikely: fewer distinct poses, until
      // the next draws move the copies apart.
      const auto poses = filter.particle_poses();
      std::set<std::pair<double, double>> distinct;
      for (const auto& p : poses) distinct.insert({p.x, p.theta});
      if (distinct.size() < poses.size()) ++fewer_after_resample;
    }
    if (i > 0 && spread() > 1e-4) ++diverse_after_update;
  }
  EXPECT_GT(resamples, 0);
  EXPECT_EQ(uniform_after_resample, resamples) << "a resample leaves equal weights";
  EXPECT_EQ(fewer_after_resample, resamples) << "a resample leaves copies";
  EXPECT_GT(diverse_after_update, 100) << "the motion model draws the particles apart";
}

// 2 m straight ahead in 2 scans or in 40: the particles spread about as far (GMapping's own
// per-scan draws would spread the 2-scan run sqrt(20) times wider).
TEST(Gmapping, TheMotionNoiseDoesNotDependOnTheScanRate) {
  const auto world = test_room();
  const auto spread_after = [&](int scans) {
    MapperConfig c = filter_config(400);
    c.gmapping.linear_update = 100.0;  // only the motion model acts
    c.gmapping.angular_update = 100.0;
    GmappingMapper filter(c);
    for (int i = 0; i <= scans; ++i) {
      const double x = -1.0 + 2.0 * i / scans;
      const int64_t t = i * 100'000;
      filter.on_odometry(t, Pose2(x, 0.0, 0.0));
      LaserScan scan = scan_of(world, Pose2(x, 0.0, 0.0));
      scan.utime = t;
      filter.on_scan(scan);
    }
    double mean = 0.0, var = 0.0;
    const auto poses = filter.particle_poses();
    for (const auto& p : poses) mean += p.theta / poses.size();
    for (const auto& p : poses) var += (p.theta - mean) * (p.theta - mean) / poses.size();
    return std::sqrt(var);
  };
  const double coarse = spread_after(2), fine = spread_after(40);
  EXPECT_GT(fine, 0.0);
  EXPECT_NEAR(coarse / fine, 1.0, 0.25);
}

// NaN, infinite and max-range readings are no beams: a scan of nothing but those is an update
// with nothing to match (poor, the particles stay at their draws), never a NaN pose.
TEST(Gmapping, BeamsWithNoReturnAreLeftOut) {
  const auto world = test_room();
  GmappingMapper filter(filter_config(10));
  for (int i = 0; i < 30; ++i) {
    const double x = -1.0 + 0.1 * i;
    const int64_t t = i * 100'000;
    filter.on_odometry(t, Pose2(x, 0.0, 0.0));
    LaserScan scan = scan_of(world, Pose2(x, 0.0, 0.0));
    scan.utime = t;
    scan.range_max = 8.0f;
    for (size_t k = 0; k < scan.size(); ++k) {
      if (i >= 20) {
        scan.ranges[k] = k % 2 ? NAN : INFINITY;  // nothing comes back
      } else if (k % 3 == 0) {
        scan.ranges[k] = NAN;
      } else if (k % 3 == 1) {
        scan.ranges[k] = 8.0f;
      }
    }
    const ScanUpdate u = filter.on_scan(scan);
    EXPECT_TRUE(std::isfinite(u.pose.x) && std::isfinite(u.pose.y) && std::isfinite(u.pose.theta));
    if (i < 20) {
      EXPECT_NEAR(u.pose.x, x + 1.0, 0.05) << "scan " << i;  // the map starts at 0
    }
  }
  EXPECT_GT(filter.counts().poor, 0);
  EXPECT_GT(filter.filter_counts().matches_refused, 0);
}

// Odometry that jumps 1 000 km (over three days, so the step is "possible") moves the particles
// there: their scans are counted as not drawn and the maps keep their size.
TEST(Gmapping, AParticleGoneAstrayDrawsNothingAndTakesNoMemory) {
  const auto world = test_room();
  GmappingMapper filter(filter_config(10));
  const auto step = [&](int64_t t, const Pose2& odometry) {
    filter.on_odometry(t, odometry);
    LaserScan scan = scan_of(world, Pose2());
    scan.utime = t;
    return filter.on_scan(scan);
  };
  step(0, Pose2());
  const size_t memory = filter.memory_bytes();
  const ScanUpdate far = step(259'200'000'000, Pose2(1e6, 0.0, 0.0));
  EXPECT_GT(far.pose.x, 0.9e6);
  EXPECT_EQ(filter.filter_counts().draws_refused, 10);
  EXPECT_LT(filter.memory_bytes(), 2 * memory);
}

TEST(Gmapping, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  const auto world = testing::ring_world();
  const auto truth = testing::ring_path();
  const auto odometry = testing::odometry_of(truth, 0.02);
  GmappingMapper a(filter_config(10, 1)), b(filter_config(10, 1)), c(filter_config(10, 2));
  for (auto* m : {&a, &b, &c}) testing::drive(*m, world, truth, odometry, 0, 80);
  const auto pa = a.scan_poses(), pb = b.scan_poses(), pc = c.scan_poses();
  ASSERT_EQ(pa.size(), 80u);
  bool differs = false;
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].x, pb[i].x);
    EXPECT_EQ(pa[i].theta, pb[i].theta);
    differs |= pa[i].x != pc[i].x || pa[i].theta != pc[i].theta;
  }
  EXPECT_TRUE(differs);
}

TEST(Gmapping, MatchesTheSameOnOneThreadAsOnMany) {
  const auto world = testing::ring_world();
  const auto truth = testing::ring_path();
  const auto odometry = testing::odometry_of(truth, 0.02);
  MapperConfig one = filter_config(8), four = filter_config(8);
  one.gmapping.threads = 1;
  four.gmapping.threads = 4;
  GmappingMapper a(one), b(four);
  testing::drive(a, world, truth, odometry, 0, 60);
  testing::drive(b, world, truth, odometry, 0, 60);
  const auto pa = a.scan_poses(), pb = b.scan_poses();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i].x, pb[i].x);
}

// Once round a 60 m loop on odometry whose heading drifts 1.1 degrees per metre: the filter's
// heading where the loop closes is within a degree of the truth.
TEST(Gmapping, ClosesASixtyMetreLoop) {
  const auto world = testing::ring_world(11.0, 6.0);
  const auto truth = testing::ring_path(11.0, 6.0);
  const auto odometry = testing::odometry_of(truth, 0.02);
  GmappingMapper filter(filter_config());
  testing::drive(filter, world, truth, odometry);
  const auto poses = filter.scan_poses();
  // The first scan back at the start's place, heading the same way.
  size_t closure = 0;
  for (size_t i = 100; i < truth.size() && closure == 0; ++i) {
    if ((truth[i].translation() - truth[0].translation()).norm() < 0.13 &&
        std::abs(wrap_angle(truth[i].theta - truth[0].theta)) < 0.01)
      closure = i;
  }
  ASSERT_GT(closure, 0u);
  const Pose2 align = truth.front() * poses.front().inverse();
  const auto heading_error = [&](const std::vector<Pose2>& p) {
    return std::abs(wrap_angle((align * p[closure]).theta - truth[closure].theta));
  };
  EXPECT_LT(heading_error(poses), 1.0 * M_PI / 180.0);
  EXPECT_GT(heading_error(odometry), 10.0 * M_PI / 180.0);
  EXPECT_LT(testing::worst_error(poses, truth), 0.3);
}

}  // namespace
}  // namespace slamnav::mapper
