// The map's rules on hand-made scans: 5 hits make an obstacle, the pathing map blocks 30 cm
// around it, beams clear what moved away, sparse and dense storage agree, files round-trip.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "mapper/mapper.hpp"
#include "mapper/prefilter.hpp"
#include "scan_fixtures.hpp"

namespace slamnav::mapper {
namespace {

// The value of the cell holding world point (x, y) in `map`, or -1 outside it.
int value_at(const OccupancyMap& map, double x, double y) {
  const Cell c = map.geometry().world_to_cell({x, y});
  return map.geometry().contains(c) ? map.at(c) : -1;
}

constexpr double kRes = 0.05;
Eigen::Vector2d center(int col, int row) {
  return {(col + 0.5) * kRes, (row + 0.5) * kRes};
}

TEST(ScanMap, ACellIsAnObstacleAfterFiveHits) {
  ScanMap map{MapConfig{}};
  const Eigen::Vector2d sensor{-1.0, 0.025};
  for (int i = 1; i <= 5; ++i) {
    map.integrate(sensor, {center(0, 0)}, true);
    const int value = value_at(map.visual_map(), 0.025, 0.025);
    if (i < 5) {
      EXPECT_EQ(value, 100 * i / 5) << i << " hits";
    } else {
      EXPECT_EQ(value, kCellOccupied);
    }
  }
  EXPECT_EQ(value_at(map.visual_map(), -0.5, 0.025), kCellFree);  // the beam's way
}

TEST(ScanMap, ThePathingMapBlocksEveryCellWithinTheRobotRadius) {
  ScanMap map{MapConfig{}};  // robot_radius 0.30 m = 6 cells
  for (int i = 0; i < 5; ++i) map.integrate({-1.0, 0.025}, {center(0, 0)}, true);
  const OccupancyMap pathing = map.pathing_map(10);
  const auto at = [&](int col, int row) {
    return value_at(pathing, center(col, row).x(), center(col, row).y());
  };
  EXPECT_EQ(at(0, 0), kCellOccupied);
  EXPECT_EQ(at(-6, 0), kCellOccupied);  // 0.30 m
  EXPECT_EQ(at(4, 4), kCellOccupied);   // 0.28 m
  EXPECT_EQ(at(0, 6), kCellOccupied);
  EXPECT_NE(at(-7, 0), kCellOccupied);  // 0.35 m
  EXPECT_EQ(at(-7, 0), kCellFree);      // ... and seen free by the beam
  EXPECT_NE(at(5, 4), kCellOccupied);   // 0.32 m
  EXPECT_EQ(at(7, 0), kCellUnknown);    // behind the obstacle: never seen
}

TEST(ScanMap, BeamsClearAnObstacleThatMovedAway) {
  const auto room = testing::test_room();
  const sim::Circle person{{0.32, 0.0}, 0.2};  // its front at x = 0.12
  const Pose2 robot(-1.2, 0.0, 0.0);
  for (const bool clearing : {true, false}) {
    MapConfig config;
    config.ray_clearing = clearing;
    MapperConfig mc;
    mc.map = config;
    mc.initial_pose = {robot.x, robot.y, robot.theta};  // the map frame is the room's
    Mapper mapper(mc);
    for (int i = 0; i < 10; ++i)
      mapper.on_scan(testing::scan_of(room, robot, 650, 0.0, 1, &person));
    ASSERT_EQ(value_at(mapper.map().visual_map(), 0.125, 0.0), kCellOccupied);
    for (int i = 0; i < 20; ++i) mapper.on_scan(testing::scan_of(room, robot));
    const int visual = value_at(mapper.map().visual_map(), 0.125, 0.0);
    const int pathing = value_at(mapper.map().pathing_map(), 0.125, 0.0);
    if (clearing) {
      EXPECT_EQ(visual, kCellFree);
      EXPECT_EQ(pathing, kCellFree);
    } else {
      EXPECT_EQ(visual, kCellOccupied);
      EXPECT_EQ(pathing, kCellOccupied);
    }
    EXPECT_EQ(value_at(mapper.map().visual_map(), 1.975, 0.0), kCellOccupied) << "the wall stays";
  }
}

// A person walks through a cell that beams had long shown free: a few scans hit it, then beams
// pass it again. The hits counted towards obstacle_hits are those since the cell was last surely
// free, so such passes never add up to an obstacle, while something that stays (five hits in a
// row) still is one.
TEST(ScanMap, HitsBeforeACellWasSurelyFreeDoNotCountTowardsAnObstacle) {
  ScanMap map{MapConfig{}};  // 5 hits; log-odds +0.85 per hit, -0.4 per pass, floor -2
  const Eigen::Vector2d sensor{-1.0, 0.025};
  const Eigen::Vector2d cell = center(0, 0), beyond = center(20, 0);
  const auto value = [&] { return value_at(map.visual_map(), cell.x(), cell.y()); };
  const auto pass = [&](int times) {
    for (int i = 0; i < times; ++i) map.integrate(sensor, {beyond}, true);
  };
  const auto hit = [&](int times) {
    for (int i = 0; i < times; ++i) map.integrate(sensor, {cell}, true);
  };
  pass(10);
  ASSERT_EQ(value(), kCellFree);
  for (int walk = 0; walk < 4; ++walk) {  // 12 hits in all, 3 at a time
    hit(3);
    EXPECT_NE(value(), kCellOccupied) << "pass " << walk;
    pass(10);
    EXPECT_EQ(value(), kCellFree) << "pass " << walk;
  }
  hit(5);
  EXPECT_EQ(value(), kCellOccupied) << "it stayed";
  // Evidence that is not yet sure freedom keeps the count: a wall cell a few beams cross.
  pass(7);
  ASSERT_EQ(value(), kCellFree);
  hit(1);
  EXPECT_EQ(value(), kCellOccupied);
}
TEST(ScanMap, BeamsMeetingAWallAtAGrazingAngleEraseItUnlessGrazedWallsAreKept) {
  // A wall along y = 1.525 (the cells of row 30), mapped head-on from below; then a sensor at
  // the origin sees its far part (x 10..20 m) at 4-9 degrees, beams a cell apart on the wall.
  for (const bool keep : {true, false}) {
    MapConfig config;
    config.keep_grazed_walls = keep;
    ScanMap map{config};
    std::vector<Eigen::Vector2d> wall;
    for (int col = 0; col < 420; ++col) wall.push_back(center(col, 30));
    for (int k = 0; k < 5; ++k) {
      for (const auto& p : wall)
        map.integrate({p.x(), 0.0}, {p}, true);  // straight up to each cell
    }
    const auto wall_cells = [&] {
      int n = 0;
      for (int col = 200; col < 400; ++col)
        n += value_at(map.visual_map(), center(col, 30).x(), center(col, 30).y()) == kCellOccupied;
      return n;
    };
    ASSERT_EQ(wall_cells(), 200);
    std::vector<Eigen::Vector2d> far(wall.begin() + 200, wall.begin() + 400);
    for (int k = 0; k < 20; ++k) map.integrate({0.0, 0.0}, far, true);
    if (keep) {
      EXPECT_EQ(wall_cells(), 200) << "the wall's own cells stay walls";
    } else {
      EXPECT_LT(wall_cells(), 100) << "beams through the wall's cells erase it";
    }
  }
}

TEST(ScanMap, BeamsPassingAlongAWallsSurfaceLeaveItWhenGrazedWallsAreKept) {
  // A wall along row 30 (y = 1.525), mapped head-on; then beams from (0, 1.2) pass through its
  // cells at 4-11 degrees (as a few centimetres of pose error across the wall make them) and
  // end 4 m beyond, on a surface across them: the end's own grazing reach does not cover them.
  const auto wall_cells_left = [](bool keep, const Eigen::Vector2d& sensor, double end_x) {
    MapConfig config;
    config.keep_grazed_walls = keep;
    ScanMap map{config};
    for (int k = 0; k < 5; ++k) {
      for (int col = 0; col < 200; ++col)
        map.integrate({center(col, 30).x(), 0.0}, {center(col, 30)}, true);
    }
    map.refresh_normals();
    std::vector<Eigen::Vector2d> far;
    for (int i = 0; i < 20; ++i) far.push_back({end_x, 1.8 + 0.05 * i});
    for (int k = 0; k < 20; ++k) map.integrate(sensor, far, false);
    int n = 0;
    for (int col = 0; col < 200; ++col)
      n += value_at(map.visual_map(), center(col, 30).x(), center(col, 30).y()) == kCellOccupied;
    return n;
  };
  EXPECT_EQ(wall_cells_left(true, {0.0, 1.2}, 8.0), 200) << "the wall's cells stay walls";
  EXPECT_LT(wall_cells_left(false, {0.0, 1.2}, 8.0), 190)
      << "without the option the beams erase them";
  // Beams across the surface (from (2, 0.3), 37-51 degrees) still clear what they cross.
  EXPECT_LT(wall_cells_left(true, {2.0, 0.3}, 4.0), 195) << "a steep beam clears the wall's cells";
}

// A person walking behind the robot down its own lane leaves a row of hits that looks like a
// wall along the corridor (row 30, x 0-10 m, mapped head-on); the beams along the corridor
// only graze it, so keep_grazed_walls would keep it. Where the robot itself drove along that
// row before, no wall can be: the same grazing beams clear it.
TEST(ScanMap, GrazingBeamsClearARowOfHitsWhereTheRobotHadDriven) {
  const auto row_cells_left = [](bool driven) {
    MapConfig config;
    config.keep_grazed_walls = true;
    ScanMap map{config};
    if (driven) {
      for (int col = 0; col < 200; col += 2) map.integrate(center(col, 30), {}, true);
    }
    for (int k = 0; k < 5; ++k) {
      for (int col = 0; col < 200; ++col)
        map.integrate({center(col, 30).x(), 0.0}, {center(col, 30)}, true);
    }
    map.refresh_normals();
    std::vector<Eigen::Vector2d> far;
    for (int i = 0; i < 20; ++i) far.push_back({8.0, 1.8 + 0.05 * i});
    for (int k = 0; k < 20; ++k) map.integrate({0.0, 1.2}, far, false);
    int n = 0;
    for (int col = 0; col < 200; ++col)
      n += value_at(map.visual_map(), center(col, 30).x(), center(col, 30).y()) == kCellOccupied;
    return n;
  };
  EXPECT_EQ(row_cells_left(false), 200) << "never driven: kept as a grazed wall";
  EXPECT_LT(row_cells_left(true), 190) << "driven: the grazing beams clear it";
}

TEST(ScanMap, ACellLeftAloneWhenItsSurfaceMovedAwayIsNoLongerAKeptWall) {
  // A line of cells along row 30 (a person's side seen in passing looks the same), mapped
  // head-on; then beams up through every cell but col 20 clear the rest. Col 20 is left alone:
  // its neighbours are gone, so it lies on no line, and beams passing along row 30 clear it as
  // they clear any point with no line normal (the matcher keeps its normal until new neighbours
  // come, but the grazing rule asks again once neighbours are removed).
  MapConfig config;
  config.keep_grazed_walls = true;
  ScanMap map{config};
  for (int k = 0; k < 5; ++k) {
    for (int col = 0; col <= 40; ++col)
      map.integrate({center(col, 30).x(), 0.0}, {center(col, 30)}, true);
  }
  map.refresh_normals();
  const auto occupied = [&](int col) {
    return value_at(map.visual_map(), center(col, 30).x(), center(col, 30).y()) == kCellOccupied;
  };
  ASSERT_TRUE(occupied(10) && occupied(20) && occupied(30));
  for (int k = 0; k < 15; ++k) {
    for (int col = 0; col <= 40; ++col) {
      if (col != 20) map.integrate({center(col, 30).x(), 0.0}, {center(col, 60)}, false);
    }
    map.refresh_normals();
  }
  ASSERT_FALSE(occupied(10) || occupied(19) || occupied(21) || occupied(30));
  ASSERT_TRUE(occupied(20));
  // Beams along row 30 from its west end, ending 2 m further on a surface across them.
  std::vector<Eigen::Vector2d> along;
  for (int i = -2; i <= 2; ++i) along.push_back({4.0, center(0, 30).y() + 0.005 * i});
  for (int k = 0; k < 5; ++k) {
    map.integrate({-0.5, center(0, 30).y()}, along, false);
    map.refresh_normals();
  }
  EXPECT_FALSE(occupied(20)) << "beams along a lone cell clear it";
}

TEST(ScanMap, BeamsClippingAWallEndsCornerEraseItUnlessOnlyCellCoresAreCleared) {
  // A wall of cells along row 30 ending at x = 1.05 m (a door jamb), mapped head-on; then beams
  // pass diagonally just beyond its end, through the door, clipping the end cell's corner.
  for (const double core : {0.3, 0.5}) {
    MapConfig config;
    config.clear_cell_core = core;
    ScanMap map{config};
    for (int k = 0; k < 5; ++k) {
      for (int col = 0; col <= 20; ++col)
        map.integrate({center(col, 30).x(), 0.0}, {center(col, 30)}, true);
    }
    const Eigen::Vector2d end_cell = center(20, 30);
    ASSERT_EQ(value_at(map.visual_map(), end_cell.x(), end_cell.y()), kCellOccupied);
    std::vector<Eigen::Vector2d> beyond;
    for (int i = 0; i < 20; ++i) beyond.push_back({-0.5 + 0.01 * i, 3.0});
    // From below-right, up-left at about 45 degrees, cutting 0.3-1.8 cm into the end cell's corner.
    for (int k = 0; k < 20; ++k) {
      for (const auto& p : beyond) {
        const Eigen::Vector2d corner(1.05, 1.55);
        const Eigen::Vector2d dir = (p - corner).normalized();
        map.integrate(corner - dir * 1.5 - Eigen::Vector2d(0.003 + 0.005 * (k % 4), 0.0), {p},
                      false);
      }
    }
    const int value = value_at(map.visual_map(), end_cell.x(), end_cell.y());
    if (core < 0.5) {
      EXPECT_EQ(value, kCellOccupied) << "the jamb's end cell stays";
    } else {
      EXPECT_NE(value, kCellOccupied) << "every crossed cell is cleared, the clipped corner too";
    }
  }
}

OccupancyMap visual_after_a_walk(const std::string& storage) {
  MapperConfig c;
  c.map.storage = storage;
  c.map.dense_size = 80.0;  // the office's 30 x 30 m wherever it lies
  Mapper mapper(c);
  const auto world = sim::office_world();
  Pose2 pose = world.start;
  for (int i = 0; i < 20; ++i) {
    mapper.on_odometry(i * 100000, pose);
    LaserScan scan = testing::scan_of(world, pose, 650, 0.005, static_cast<unsigned>(i));
    scan.utime = i * 100000;
    mapper.on_scan(scan);
    pose = pose * Pose2(0.1, 0.0, 0.02);
  }
  return mapper.map().visual_map();
}

TEST(ScanMap, SparseAndDenseStorageMakeTheSameMap) {
  const OccupancyMap sparse = visual_after_a_walk("sparse");
  const OccupancyMap dense = visual_after_a_walk("dense");
  ASSERT_EQ(sparse.geometry().width(), dense.geometry().width());
  ASSERT_EQ(sparse.geometry().height(), dense.geometry().height());
  EXPECT_EQ(sparse.geometry().origin(), dense.geometry().origin());
  EXPECT_EQ(sparse.cells(), dense.cells());
  size_t obstacles = 0;
  for (const auto v : sparse.cells()) obstacles += v == kCellOccupied;
  EXPECT_GT(obstacles, 500u);
}

TEST(ScanMap, ADenseWindowDropsWhatLiesOutside) {
  MapConfig c;
  c.storage = "dense";
  c.dense_size = 2.0;
  ScanMap map(c);
  map.integrate({0.0, 0.0}, {{0.5, 0.0}, {5.0, 0.0}}, true);
  EXPECT_EQ(map.reference_size(), 1u);
}

TEST(ScanMap, PointsBeyondAnyMapAreLeftOutNotIndexed) {
  ScanMap map{MapConfig{}};
  const double far = 1e12, nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(map.cell_of({far, -far}).col, ScanMap::kFarthestCell);
  EXPECT_EQ(map.cell_of({far, -far}).row, -ScanMap::kFarthestCell);
  EXPECT_EQ(map.cell_of({nan, 0.0}).col, ScanMap::kFarthestCell);
  map.integrate({0.0, 0.0}, {{far, 0.0}, {0.0, -far}, {nan, 1.0}, {1.0, 0.0}}, true);
  EXPECT_EQ(map.reference_size(), 1u) << "only the point 1 m ahead";
  map.integrate({far, far}, {{1.0, 0.0}}, true);
  EXPECT_EQ(map.reference_size(), 1u) << "a sensor beyond any map maps nothing";
}

TEST(ScanMap, SparseMemoryGrowsWithTheArea) {
  ScanMap map{MapConfig{}};
  map.integrate({0.0, 0.0}, {{0.5, 0.0}}, true);
  const size_t small = map.memory_bytes();
  map.integrate({0.0, 0.0}, {{20.5, 0.0}}, true);  // a 20 m beam: about 20 more blocks
  EXPECT_GT(map.memory_bytes(), 10 * small / 2);
  EXPECT_LT(map.memory_bytes(), 1u << 22);  // far from a dense 40 x 40 m window
}

class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("slamnav-mapper-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(ScanMap, SaveThenLoadGivesTheSameMap) {
  TempDir dir;
  MapperConfig c;
  Mapper mapper(c);
  const auto world = sim::office_world();
  for (int i = 0; i < 5; ++i) {
    mapper.on_odometry(i * 100000, Pose2(0.05 * i, 0, 0));
    LaserScan scan = testing::scan_of(world, world.start * Pose2(0.05 * i, 0, 0), 650, 0.005,
                                      static_cast<unsigned>(i));
    scan.utime = i * 100000;
    mapper.on_scan(scan);
  }
  mapper.save(dir.str());
  EXPECT_TRUE(std::filesystem::exists(dir.str() + "/visual.png"));
  EXPECT_TRUE(std::filesystem::exists(dir.str() + "/pathing.yaml"));
  Mapper loaded = Mapper::load(dir.str(), c);
  EXPECT_EQ(loaded.map().visual_map().cells(), mapper.map().visual_map().cells());
  EXPECT_EQ(loaded.map().pathing_map().cells(), mapper.map().pathing_map().cells());
  EXPECT_EQ(loaded.map().reference_size(), mapper.map().reference_size());
  EXPECT_NEAR(loaded.map_from_odom().x, mapper.map_from_odom().x, 1e-5);
  // Both go on alike: the next scan lands on the same pose.
  auto next = testing::scan_of(world, world.start * Pose2(0.3, 0, 0), 650, 0.005, 9);
  next.utime = 600000;
  mapper.on_odometry(next.utime, Pose2(0.29, 0.01, 0));
  loaded.on_odometry(next.utime, Pose2(0.29, 0.01, 0));
  const auto a = mapper.on_scan(next).pose;
  const auto b = loaded.on_scan(next).pose;
  // Not to the micrometre: the file leaves removed points out, so a cell whose nearest point
  // was removed finds another one, and normals are recomputed all at once. With the door
  // frames beside the start the two differ by 2.1 mm; both lie within a centimetre of the truth.
  EXPECT_NEAR(a.x, b.x, 5e-3);
  EXPECT_NEAR(a.y, b.y, 5e-3);
  for (const Pose2& p : {a, b}) {
    EXPECT_NEAR(p.x, 0.3, 0.01);
    EXPECT_NEAR(p.y, 0.0, 0.01);
  }
}

TEST(ScanMap, ATruncatedMapFileIsAClearError) {
  TempDir dir;
  ScanMap map{MapConfig{}};
  map.integrate({0.0, 0.0}, {{1.0, 0.0}, {1.0, 0.5}}, true);
  const std::string path = dir.str() + "/map.cells";
  map.save_raw(path, Pose2());
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  try {
    ScanMap::load_raw(path, MapConfig{});
    FAIL() << "a truncated file loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "P5 not a map\n";
  EXPECT_THROW(ScanMap::load_raw(path, MapConfig{}), std::runtime_error);
}

// A map file as save_raw writes it, from its parts: cells (col, row) and reference points.
void write_map_file(const std::string& path, uint64_t cells_declared,
                    const std::vector<std::pair<int32_t, int32_t>>& cells,
                    const std::vector<Eigen::Vector2d>& points) {
  std::ofstream out(path, std::ios::binary);
  out << "SLAMNAV-SCANMAP 1\n";
  const double resolution = 0.05;
  const uint64_t point_count = points.size();
  out.write(reinterpret_cast<const char*>(&resolution), sizeof resolution);
  out.write(reinterpret_cast<const char*>(&cells_declared), sizeof cells_declared);
  out.write(reinterpret_cast<const char*>(&point_count), sizeof point_count);
  for (const auto& [col, row] : cells) {
    const uint16_t hits = 5;
    const float log_odds = 1.0f;
    out.write(reinterpret_cast<const char*>(&col), sizeof col);
    out.write(reinterpret_cast<const char*>(&row), sizeof row);
    out.write(reinterpret_cast<const char*>(&hits), sizeof hits);
    out.write(reinterpret_cast<const char*>(&log_odds), sizeof log_odds);
  }
  for (const auto& p : points) {
    out.write(reinterpret_cast<const char*>(&p.x()), sizeof(double));
    out.write(reinterpret_cast<const char*>(&p.y()), sizeof(double));
  }
  out << "END\n";
}

// Crafted files that crashed --load-map or grew the mapper to gigabytes are refused, naming
// the file and what is wrong; an intact one of the same shape loads.
TEST(ScanMap, AMapFileWhoseCountsOrPlacesNoMapHasIsRefused) {
  TempDir dir;
  const std::string path = dir.str() + "/map.cells";
  const auto refused = [&](const std::string& why) {
    try {
      ScanMap::load_raw(path, MapConfig{});
      ADD_FAILURE() << "loaded: " << why;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  write_map_file(path, 1, {{20, 0}}, {{1.0, 0.0}});
  EXPECT_EQ(ScanMap::load_raw(path, MapConfig{}).reference_size(), 1u);
  write_map_file(path, 1'000'000'000, {{20, 0}}, {{1.0, 0.0}});
  refused("do not fit");
  write_map_file(path, 1, {{INT32_MAX - 1, 0}}, {{1.0, 0.0}});
  refused("beyond any map");
  write_map_file(path, 1, {{20, 0}}, {{1e300, 0.0}});
  refused("beyond any map");
  // Two cells 600 km apart: a window over both would be 12 million cells square.
  write_map_file(path, 2, {{0, 0}, {12'000'000, 12'000'000}}, {});
  refused("more than the 100000000 one drawn map may hold");
  write_map_file(path, 1, {{0, 0}}, {{600'000.0, 600'000.0}});
  refused("reference point 0: the map's cells span");
  // 10 000 cells within the window, each in a 1 m block of its own: 140 kB of file for 80 MB
  // of blocks.
  std::vector<std::pair<int32_t, int32_t>> scattered;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) scattered.emplace_back(i * 40, j * 40);
  write_map_file(path, scattered.size(), scattered, {});
  refused("its cells spread over more memory than a map of its size needs");
  // Two cells 150 m apart each way: 62 bytes of cells whose window would take 144 MB to draw.
  write_map_file(path, 2, {{0, 0}, {2999, 2999}}, {});
  refused("MB to draw its window of 9000000 cells");
  // The same two cells 50 m apart: 16 MB to draw, as a map that size needs.
  write_map_file(path, 2, {{0, 0}, {999, 999}}, {});
  EXPECT_EQ(ScanMap::load_raw(path, MapConfig{}).visual_map(0).geometry().cell_count(), 1'000'000u);
}

// The map and the pose it resumes with are one file: a kill between two renames cannot pair a
// new map with an old pose. A version 1 file (no pose) still loads with map_from_odom.txt.
TEST(ScanMap, TheMapAndItsOdometryFrameAreOneFileAndOldFoldersStillLoad) {
  TempDir dir;
  ScanMap map{MapConfig{}};
  map.integrate({0.0, 0.0}, {{1.0, 0.0}, {1.0, 0.5}}, true);
  save_map_folder(dir.str(), map, Pose2(0.5, -0.25, 0.1));
  EXPECT_EQ(ScanMap::raw_version(dir.str() + "/map.cells"), 2);
  // A stale copy of the pose (or none) does not change what is loaded.
  std::ofstream(dir.str() + "/map_from_odom.txt") << "9 9 0\n";
  EXPECT_NEAR(load_map_folder(dir.str(), MapConfig{}).map_from_odom.x, 0.5, 1e-12);
  std::filesystem::remove(dir.str() + "/map_from_odom.txt");
  EXPECT_TRUE(Mapper::has_saved_map(dir.str()));
  EXPECT_NO_THROW(Mapper::check_map_folder(dir.str()));
  const SavedMap saved = load_map_folder(dir.str(), MapConfig{});
  EXPECT_NEAR(saved.map_from_odom.y, -0.25, 1e-12);
  EXPECT_NEAR(saved.map_from_odom.theta, 0.1, 1e-12);
  EXPECT_EQ(saved.map.reference_size(), map.reference_size());

  // Version 1: the same cells without the pose, which map_from_odom.txt holds.
  write_map_file(dir.str() + "/map.cells", 1, {{20, 0}}, {{1.0, 0.0}});
  EXPECT_EQ(ScanMap::raw_version(dir.str() + "/map.cells"), 1);
  EXPECT_FALSE(Mapper::has_saved_map(dir.str()));
  EXPECT_THROW(Mapper::check_map_folder(dir.str()), std::invalid_argument);
  std::ofstream(dir.str() + "/map_from_odom.txt") << "1.5 2 0.25\n";
  EXPECT_TRUE(Mapper::has_saved_map(dir.str()));
  EXPECT_NEAR(load_map_folder(dir.str(), MapConfig{}).map_from_odom.x, 1.5, 1e-12);
}

TEST(ScanMap, AMapSpreadWiderThanAWindowCanHoldIsNotDrawn) {
  ScanMap map{MapConfig{}};
  map.integrate({0.0, 0.0}, {{1.0, 0.0}}, true);
  map.integrate({600'000.0, 600'000.0}, {{600'001.0, 600'000.0}}, true);
  EXPECT_THROW(map.visual_map(), std::runtime_error);
  EXPECT_THROW(map.pathing_map(), std::runtime_error);
  ScanMap near{MapConfig{}};
  near.integrate({0.0, 0.0}, {{1.0, 0.0}, {400.0, 0.0}}, true);
  EXPECT_EQ(near.visual_map().geometry().width(), 8001);  // the sensor to 400 m at 5 cm: fine
}

}  // namespace
}  // namespace slamnav::mapper

namespace slamnav::mapper {
namespace {

TEST(Prefilter, VoxelGridThinsAndOutlierRemovalDropsIsolatedPoints) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 100; ++i)
    points.emplace_back(1.0 + 0.005 * i, 0.0);  // 0.5 m of wall, 5 mm apart
  points.emplace_back(3.0, 3.0);                // a lone return
  EXPECT_EQ(prefilter(points, PrefilterConfig{}).size(), points.size()) << "off by default";
  PrefilterConfig voxel;
  voxel.voxel = 0.05;
  const auto thinned = prefilter(points, voxel);
  EXPECT_LE(thinned.size(), 13u);
  EXPECT_GE(thinned.size(), 10u);
  PrefilterConfig outliers;
  outliers.outlier_radius = 0.1;
  const auto kept = prefilter(points, outliers);
  EXPECT_EQ(kept.size(), 100u);
  for (const auto& p : kept) EXPECT_LT(p.y(), 1.0);
}

}  // namespace
}  // namespace slamnav::mapper
