// The graph mapper on a loop: odometry with a heading bias bends the front end's path, a loop
// closure at the start straightens it; a stall of the odometry does not double a turn.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "mapper/graph_mapper.hpp"
#include "scan_fixtures.hpp"

namespace slamnav::mapper {
namespace {

using testing::odometry_of;
using testing::ring_path;
using testing::worst_error;

// Feeds scans [from, to) of the ring path (all by default).
template <class M>
std::vector<Pose2> run(M& mapper, const std::vector<Pose2>& truth,
                       const std::vector<Pose2>& odometry, size_t from = 0, size_t to = SIZE_MAX) {
  return testing::drive(mapper, testing::ring_world(), truth, odometry, from, to);
}

MapperConfig config() {
  MapperConfig c;
  c.graph.submap_length = 5.0;
  return c;
}

// The ring's front end follows the truth closely enough that its loops agree with it (below
// loop_solve_chi2): here every loop is solved.
TEST(GraphMapper, ALoopClosureStraightensWhatBiasedOdometryBent) {
  const auto truth = ring_path();
  const auto odometry = odometry_of(truth, 0.02);
  MapperConfig c = config();
  c.graph.loop_solve_chi2 = 0.0;
  GraphMapper graph(c);
  run(graph, truth, odometry);
  graph.finish();
  EXPECT_GT(graph.graph_counts().loops_found, 0);
  EXPECT_GT(graph.graph_counts().optimisations, 0);
  EXPECT_GT(graph.submap_count(), 5u);
  const double graph_error = worst_error(graph.scan_poses(), truth);
  EXPECT_LT(graph_error, 0.15);
  EXPECT_GT(worst_error(odometry, truth), 10.0 * graph_error);
}

TEST(GraphMapper, AStalledOdometryDoesNotCountATurnTwice) {
  const auto truth = ring_path();
  // Stall through the first corner (scans 72 .. 77 turn on the spot by 90 degrees).
  const auto odometry = odometry_of(truth, 0.0, 72, 5);
  GraphMapper graph(config());
  const auto poses = run(graph, truth, odometry);
  for (size_t i = 68; i < 85; ++i)
    EXPECT_LT(std::abs(wrap_angle(poses[i].theta - truth[i].theta)), 0.05) << "scan " << i;
}

// East along the bare corridor's centre line from x = -16, `step` m a scan, `scans` scans.
std::vector<Pose2> east_along_the_corridor(double step, int scans) {
  std::vector<Pose2> path;
  for (int i = 0; i < scans; ++i) path.emplace_back(-16.0 + step * i, 0.0, 0.0);
  return path;
}

// The odometry stands while the scans show the robot driving on (a stall, not a stop): the
// match where it went on is taken, though the match where the odometry stands fits as well
// everywhere but on the far end wall.
TEST(GraphMapper, AStallInABareCorridorIsMatchedWhereTheRobotWentOn) {
  const auto truth = east_along_the_corridor(0.5, 20);
  GraphMapper graph(config());
  const auto poses =
      testing::drive(graph, testing::bare_corridor(), truth, odometry_of(truth, 0.0, 10, 4));
  // Where the odometry stood they would be 0.5 .. 2 m off; the bare corridor lets even
  // well-fed matches slide a little (0.06 m at scan 9).
  for (size_t i = 10; i < 14; ++i)
    EXPECT_LT((poses[i].translation() - truth[i].translation()).norm(), 0.25) << "scan " << i;
}

// A robot that really stops there (the same standing odometry) stays where it stopped.
TEST(GraphMapper, AStopInABareCorridorStaysWhereTheRobotStopped) {
  auto truth = east_along_the_corridor(0.5, 10);
  truth.insert(truth.end(), 10, truth.back());
  GraphMapper graph(config());
  const auto poses =
      testing::drive(graph, testing::bare_corridor(), truth, odometry_of(truth, 0.0));
  for (size_t i = 10; i < truth.size(); ++i)
    EXPECT_LT((poses[i].translation() - truth[i].translation()).norm(), 0.1) << "scan " << i;
}

TEST(GraphMapper, ReplayedTwiceGivesTheSamePoses) {
  const auto truth = ring_path();
  const auto odometry = odometry_of(truth, 0.02);
  GraphMapper a(config()), b(config());
  run(a, truth, odometry);
  run(b, truth, odometry);
  const auto pa = a.scan_poses(), pb = b.scan_poses();
  for (size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa[i].x, pb[i].x) << i;
    ASSERT_EQ(pa[i].theta, pb[i].theta) << i;
  }
}

// East through the test room at 5 cm a scan, `dash` m a scan while the odometry stalls (from
// scan 20 for `stalled` scans; it catches up at the next), then 5 cm again.
std::vector<Pose2> a_dash_through_a_stall(double dash, int stalled) {
  std::vector<Pose2> path;
  double x = -1.7;
  for (int i = 0; i < 40; ++i) {
    path.emplace_back(x, -0.2, 0.0);
    x += i >= 19 && i < 20 + stalled ? dash : 0.05;
  }
  return path;
}

// Scans 20 .. 20 + stalled - 1 of a dash through a stall, matched with a short max_correction
// and no wider search, so that they are poor; their final poses' largest error.
double stalled_scans_error(double dash, int stalled, GraphMapper& graph) {
  const auto truth = a_dash_through_a_stall(dash, stalled);
  testing::drive(graph, testing::test_room(), truth, odometry_of(truth, 0.0, 20, stalled));
  graph.finish();
  const auto poses = graph.scan_poses();
  double worst = 0.0;
  for (size_t i = 20; i < static_cast<size_t>(20 + stalled); ++i)
    worst = std::max(worst, (poses[i].translation() - truth[i].translation()).norm());
  return worst;
}

MapperConfig poor_while_stalled() {
  MapperConfig c = config();
  c.match.max_correction = 0.1;
  c.recovery.enabled = false;
  return c;
}

TEST(GraphMapper, ScansLeftPoorByAStallArePutBetweenTheMatchesEitherSide) {
  GraphMapper graph(poor_while_stalled());
  // At the stall's pose they would be 0.3 and 0.6 m off.
  EXPECT_LT(stalled_scans_error(0.3, 2, graph), 0.05);
  EXPECT_EQ(graph.counts().poor, 2);
}

TEST(GraphMapper, ALongStallIsNoReasonToStartAfresh) {
  GraphMapper graph(poor_while_stalled());
  const double error = stalled_scans_error(0.1, 7, graph);
  EXPECT_EQ(graph.counts().poor, 7);  // more than lost_after = 5
  EXPECT_EQ(graph.graph_counts().restarts, 0);
  EXPECT_LT(error, 0.05);
}

// 20 s standing in the ring's corridor, then 2.5 m creeping at 5 cm a scan (a scan every 0.2 s).
std::vector<Pose2> stand_then_creep() {
  std::vector<Pose2> path(100, Pose2(-8.0, -5.0, 0.0));
  for (int i = 1; i <= 50; ++i) path.emplace_back(-8.0 + 0.05 * i, -5.0, 0.0);
  return path;
}

TEST(GraphMapper, StandingOrCreepingInsertsAScanPerPeriodOrDistance) {
  const auto truth = stand_then_creep();
  MapperConfig c = config();
  c.graph.insert_distance = 0.2;
  GraphMapper graph(c);
  run(graph, truth, odometry_of(truth, 0.0));
  const auto nodes = graph.saved_graph().nodes;
  ASSERT_EQ(nodes.size(), truth.size());
  std::vector<size_t> inserted;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].inserted) inserted.push_back(i);
  // Standing: the first scan and one every insert_period = 5 s (25 scans).
  const std::vector<size_t> standing(inserted.begin(), inserted.begin() + 4);
  EXPECT_EQ(standing, (std::vector<size_t>{0, 25, 50, 75}));
  // Creeping: one every insert_distance = 0.2 m of matched path, so about 2.5 m / 0.2 m.
  size_t creeping = 0;
  for (size_t k = 1; k < inserted.size(); ++k) {
    if (inserted[k] < 100) continue;
    ++creeping;
    const Pose2 step = between(nodes[inserted[k - 1]].local, nodes[inserted[k]].local);
    const bool period_passed = inserted[k] - inserted[k - 1] >= 25;
    EXPECT_TRUE(step.translation().norm() >= 0.19 || period_passed) << "scan " << inserted[k];
  }
  EXPECT_GE(creeping, 10u);
  EXPECT_LE(creeping, 14u);
  for (const auto& n : nodes) EXPECT_EQ(n.points.empty(), !n.inserted);
}

TEST(GraphMapper, ByDefaultEveryMatchedScanIsInserted) {
  const auto truth = stand_then_creep();
  GraphMapper graph(config());  // insert_distance 0, the default
  run(graph, truth, odometry_of(truth, 0.0));
  for (const auto& n : graph.saved_graph().nodes) EXPECT_TRUE(n.inserted);
}

// Once round the ring on biased odometry, with a live map redrawn beyond `redraw_tolerance`,
// and a solve for every loop (the ring's loops agree with the front end's poses).
GraphMapper live_ring_run(double redraw_tolerance) {
  const auto truth = ring_path();
  MapperConfig c = config();
  c.graph.redraw_tolerance = redraw_tolerance;
  c.graph.loop_solve_chi2 = 0.0;
  GraphMapper graph(c, LiveMap::kOn);
  run(graph, truth, odometry_of(truth, 0.02));
  return graph;
}

// Incremental = full recompute: with no tolerance the live map is redrawn in the background
// after solves (applied scans later, with the scans drawn since on top), and once finished it
// is every matched scan at its final pose, as render() draws them all anew.
TEST(GraphMapper, AFinishedLiveMapWithNoToleranceIsTheFullRender) {
  GraphMapper graph = live_ring_run(0.0);
  const long redraws_while_running = graph.graph_counts().redraws;
  graph.finish();
  EXPECT_GT(redraws_while_running, 0);
  const auto live = graph.map().visual_map(), full = graph.render().visual_map();
  ASSERT_EQ(live.geometry().width(), full.geometry().width());
  ASSERT_EQ(live.geometry().height(), full.geometry().height());
  EXPECT_EQ(live.cells(), full.cells());
}

TEST(GraphMapper, CorrectionsWithinTheToleranceLeaveTheLiveMapAsDrawn) {
  GraphMapper graph = live_ring_run(100.0);
  graph.finish();
  EXPECT_GT(graph.graph_counts().optimisations, 0);
  EXPECT_EQ(graph.graph_counts().redraws, 0);
  EXPECT_GT(graph.map().reference_size(), 0u);
}

// A restarted mapper goes on in the saved map: the odometry it is given puts the robot 10 cm aside
// and 3 degrees off, and its first scan is already matched back into the saved walls.
TEST(GraphMapper, AResumedMapperLocalisesInTheSavedMap) {
  const auto truth = ring_path();
  const auto odometry = odometry_of(truth, 0.0);
  const size_t half = truth.size() / 2;
  GraphMapper first(config(), LiveMap::kOn);
  const auto before = run(first, truth, odometry, 0, half);
  // Where the saved map stands relative to the truth: the drift of the first run.
  const double drift = (before.back().translation() - truth[half - 1].translation()).norm();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("slamnav-graph-resume-" + std::to_string(::getpid()));
  first.save(dir.string());
  GraphMapper resumed = GraphMapper::load(dir.string(), config(), LiveMap::kOn);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(resumed.map().reference_size(), first.map().reference_size());
  const Pose2 off = truth[half] * Pose2(0.0, 0.1, 0.05) * truth[half].inverse();
  std::vector<Pose2> stale;
  for (const auto& o : odometry) stale.push_back(off * o);
  const auto poses = run(resumed, truth, stale, half, half + 20);
  ASSERT_LT(drift, 0.05);
  for (size_t i = 0; i < poses.size(); ++i) {
    const Pose2& t = truth[half + i];
    EXPECT_LT((poses[i].translation() - t.translation()).norm(), drift + 0.01)
        << "scan " << half + i;
    EXPECT_LT(std::abs(wrap_angle(poses[i].theta - t.theta)), 0.01) << "scan " << half + i;
  }
  EXPECT_GT(resumed.render().reference_size(), first.map().reference_size());
}

// Stopped half way round the ring and resumed from its save, the graph goes on with its scans
// and submaps: the loop at the end closes into the submaps from before the restart and
// straightens the path as in one run, where a resume on the flat map had nothing to close into.
TEST(GraphMapper, AResumedGraphClosesTheLoopIntoTheSubmapsFromBeforeTheRestart) {
  const auto truth = ring_path();
  const auto odometry = odometry_of(truth, 0.02);
  const size_t half = truth.size() / 2;
  MapperConfig c = config();
  c.graph.loop_solve_chi2 = 0.0;
  GraphMapper first(c, LiveMap::kOn);
  run(first, truth, odometry, 0, half);
  const auto dir =
      std::filesystem::temp_directory_path() / ("slamnav-graph-loop-" + std::to_string(::getpid()));
  first.save(dir.string());
  ASSERT_TRUE(std::filesystem::exists(dir / "graph.bin"));
  GraphMapper resumed = GraphMapper::load(dir.string(), c, LiveMap::kOn);
  std::filesystem::remove(dir / "graph.bin");
  GraphMapper flat = GraphMapper::load(dir.string(), c, LiveMap::kOn);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(resumed.submap_count(), first.submap_count());
  EXPECT_EQ(resumed.scan_poses().size(), half);
  EXPECT_EQ(flat.submap_count(), 0u);
  run(resumed, truth, odometry, half);
  run(flat, truth, odometry, half);
  resumed.finish();
  flat.finish();
  // Most of the resumed graph's loops close into the submaps from before the restart, which
  // the flat resume lacks (docs/deploy.md: the counts on x86 and arm64).
  EXPECT_GE(resumed.graph_counts().loops_found, 10);
  EXPECT_LT(4 * flat.graph_counts().loops_found, resumed.graph_counts().loops_found)
      << "only its new submaps to close into";
  const auto poses = resumed.scan_poses();
  ASSERT_EQ(poses.size(), truth.size());
  EXPECT_LT(worst_error(poses, truth), 0.15);
}

// What a save holds comes back as it was (points to float precision), and a file cut short
// (at its start, in its header, its scans, its end) or naming a scan it does not hold is
// refused with the file's name.
TEST(GraphFile, ASavedGraphLoadsAsItWasAndADamagedOneIsRefused) {
  const auto truth = ring_path();
  GraphMapper graph(config());
  run(graph, truth, odometry_of(truth, 0.02), 0, 80);
  const SavedGraph saved = graph.saved_graph();
  ASSERT_GT(saved.submaps.size(), 1u);
  ASSERT_GT(saved.constraints.size(), saved.nodes.size());
  const auto path = std::filesystem::temp_directory_path() /
                    ("slamnav-graph-file-" + std::to_string(::getpid()) + ".bin");
  save_graph(path.string(), saved);
  const SavedGraph loaded = load_graph(path.string());
  ASSERT_EQ(loaded.nodes.size(), saved.nodes.size());
  for (size_t i = 0; i < saved.nodes.size(); ++i) {
    EXPECT_EQ(loaded.nodes[i].global.theta, saved.nodes[i].global.theta);
    EXPECT_EQ(loaded.nodes[i].inserted, saved.nodes[i].inserted);
    ASSERT_EQ(loaded.nodes[i].points.size(), saved.nodes[i].points.size());
    for (size_t k = 0; k < saved.nodes[i].points.size(); ++k)
      EXPECT_LT((loaded.nodes[i].points[k] - saved.nodes[i].points[k]).norm(), 1e-5);
  }
  ASSERT_EQ(loaded.submaps.size(), saved.submaps.size());
  EXPECT_EQ(loaded.submaps.back().scan_ids, saved.submaps.back().scan_ids);
  ASSERT_EQ(loaded.constraints.size(), saved.constraints.size());
  EXPECT_EQ(loaded.constraints.back().from, saved.constraints.back().from);
  EXPECT_EQ(loaded.constraints.back().information, saved.constraints.back().information);
  EXPECT_EQ(loaded.window, saved.window);

  const auto size = std::filesystem::file_size(path);
  for (const uintmax_t cut :
       {uintmax_t{0}, uintmax_t{10}, uintmax_t{60}, size / 3, size / 2, size - 5, size - 1}) {
    std::filesystem::resize_file(path, cut);
    try {
      load_graph(path.string());
      ADD_FAILURE() << "a file cut at " << cut << " of " << size << " bytes loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
    }
    save_graph(path.string(), saved);
  }
  SavedGraph wrong = saved;
  wrong.window.push_back(static_cast<int>(saved.nodes.size()));
  save_graph(path.string(), wrong);
  try {
    load_graph(path.string());
    ADD_FAILURE() << "a window naming a scan the file does not hold loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a local map scan is " +
                                         std::to_string(saved.nodes.size()) + ", not one of"),
              std::string::npos)
        << e.what();
  }
  // The LIDAR's beams start at its sensor: one saved a thousand kilometres off the robot would
  // have its beams cleared across the world.
  SavedGraph far_sensor = saved;
  far_sensor.nodes.back().sensor = Eigen::Vector2d(-3.1e6, 0.0);
  save_graph(path.string(), far_sensor);
  try {
    load_graph(path.string());
    ADD_FAILURE() << "a sensor 3 100 km from its robot loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'s sensor is not within"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// Resuming builds every saved submap's search grid, a dense grid over its scans' walls: one
// whose scans lie far apart makes it as wide. A file that moves one scan 5 km off is refused
// before anything is drawn, naming itself (its maps alone, sparse, would fit); the file as
// saved loads.
TEST(GraphFile, AResumeWhoseSubmapSpreadsWiderThanItsFileAllowsIsRefused) {
  const auto truth = ring_path();
  GraphMapper graph(config());
  run(graph, truth, odometry_of(truth, 0.02), 0, 80);
  SavedGraph saved = graph.saved_graph();
  const auto dir =
      std::filesystem::temp_directory_path() / ("slamnav-graph-wide-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = (dir / "graph.bin").string();
  save_graph(file, saved);
  EXPECT_NO_THROW(GraphMapper::load(dir.string(), config(), LiveMap::kOff));
  const int moved = saved.submaps.back().scan_ids.front();
  ASSERT_FALSE(saved.nodes[static_cast<size_t>(moved)].points.empty());
  saved.nodes[static_cast<size_t>(moved)].global = Pose2(5000.0, 5000.0, 0.0);
  save_graph(file, saved);
  try {
    GraphMapper::load(dir.string(), config(), LiveMap::kOff);
    ADD_FAILURE() << "a submap with a scan 5 km off the others loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file + ": its scans spread over more memory", 0), 0u)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace slamnav::mapper
