// Layout (little-endian): "SLAMNAV-GRAPH 1\n", f64 x, y, theta of map_from_odom, f64 path,
// f64 path_at_last_loop, u64 counts of nodes, submaps, constraints and window scans; per node
// f64 local x, y, theta, f64 global x, y, theta, f64 sensor x, y, u8 inserted, u64 point count
// and f32 x, y per point (robot frame: f32 keeps micrometres at LIDAR ranges, and halves the
// file); per submap f64 origin x, y, theta, f64 global x, y, theta, i32 first scan, f64 path at
// its start and end, u64 scan count, i32 per scan; per constraint i32 from, i32 to, f64 x, y,
// theta, f64 information (9, row-major), u8 robust; i32 per window scan; then "END\n".
#include "graph_file.hpp"

#include <cmath>
#include <filesystem>

#include "binary_file.hpp"
#include "slamnav/common/atomic_file.hpp"

namespace slamnav::mapper {
namespace {

constexpr char kMagic[] = "SLAMNAV-GRAPH 1\n";
constexpr char kEnd[] = "END\n";
// No LIDAR sees farther, and no building is larger: beyond is damage.
constexpr double kFarthestPoint = 1000.0;  // m from the robot
// The LIDAR sits on the robot: its beams start there. Farther out is damage.
constexpr double kFarthestSensor = 10.0;  // m from the robot
constexpr double kFarthestPose = 1e6;     // m from the map's origin
constexpr uint64_t kPoseBytes = 3 * sizeof(double);
constexpr uint64_t kPointBytes = 2 * sizeof(float);
constexpr uint64_t kNodeBytes = 2 * kPoseBytes + 2 * sizeof(double) + 1 + sizeof(uint64_t);
constexpr uint64_t kSubmapBytes =
    2 * kPoseBytes + sizeof(int32_t) + 2 * sizeof(double) + sizeof(uint64_t);
constexpr uint64_t kConstraintBytes = 2 * sizeof(int32_t) + kPoseBytes + 9 * sizeof(double) + 1;

void put_pose(std::ofstream& out, const Pose2& p) {
  put(out, p.x);
  put(out, p.y);
  put(out, p.theta);
}

class GraphReader {
 public:
  explicit GraphReader(const std::string& path) : r_{std::ifstream(path, std::ios::binary), path} {
    if (!r_.in) throw std::runtime_error(path + ": cannot open");
    size_ = static_cast<uint64_t>(std::filesystem::file_size(path));
  }
  // A count of items of `bytes` each that must fit what is left of the file before anything is
  // allocated for them.
  uint64_t count(uint64_t bytes, const std::string& what) {
    const auto n = r_.get<uint64_t>(what.c_str());
    const uint64_t left = size_ - static_cast<uint64_t>(r_.in.tellg());
    if (n > left / bytes)
      fail(what + " counts " + std::to_string(n) + ", more than its " + std::to_string(left) +
           " bytes left hold (truncated or damaged)");
    return n;
  }
  double number(const std::string& what) {
    const auto v = r_.get<double>(what.c_str());
    if (!std::isfinite(v)) fail(what + " is not finite");
    return v;
  }
  Pose2 pose(const std::string& what) {
    const double x = number(what), y = number(what), theta = number(what);
    if (!(std::abs(x) <= kFarthestPose && std::abs(y) <= kFarthestPose))
      fail(what + " lies farther than " + std::to_string(kFarthestPose) + " m out");
    return {x, y, theta};
  }
  int index(int32_t below, const std::string& what) {
    const auto i = r_.get<int32_t>(what.c_str());
    if (i < 0 || i >= below)
      fail(what + " is " + std::to_string(i) + ", not one of 0 .. " + std::to_string(below - 1));
    return i;
  }
  template <class T>
  T get(const std::string& what) {
    return r_.get<T>(what.c_str());
  }
  void expect(const char* text, const char* what) { r_.expect(text, what); }
  void expect_end() {
    if (static_cast<uint64_t>(r_.in.tellg()) != size_) fail("bytes follow its end marker");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(r_.path + ": " + what);
  }

 private:
  BinaryReader r_;
  uint64_t size_ = 0;
};

SavedGraph::Node read_node(GraphReader& r, const std::string& name) {
  SavedGraph::Node n;
  n.local = r.pose(name + "'s local pose");
  n.global = r.pose(name + "'s global pose");
  n.sensor.x() = r.number(name + "'s sensor");
  n.sensor.y() = r.number(name + "'s sensor");
  if (!(n.sensor.norm() <= kFarthestSensor))
    r.fail(name + "'s sensor is not within " + std::to_string(kFarthestSensor) + " m of the robot");
  n.inserted = r.get<uint8_t>(name) != 0;
  const uint64_t points = r.count(kPointBytes, name + "'s points");
  n.points.reserve(points);
  for (uint64_t k = 0; k < points; ++k) {
    const auto x = r.get<float>(name + "'s points");  // one by one: argument order is unspecified
    const auto y = r.get<float>(name + "'s points");
    const Eigen::Vector2d p(x, y);
    if (!(p.norm() <= kFarthestPoint))
      r.fail(name + "'s point " + std::to_string(k) + " is not within " +
             std::to_string(kFarthestPoint) + " m of the robot");
    n.points.push_back(p);
  }
  return n;
}

// Scans as the graph lists them: each once, in the order they came.
std::vector<int> read_scan_ids(GraphReader& r, int32_t nodes, const std::string& what) {
  std::vector<int> ids;
  const uint64_t n = r.count(sizeof(int32_t), what + " count");
  for (uint64_t k = 0; k < n; ++k) {
    ids.push_back(r.index(nodes, what));
    if (k > 0 && ids[k] <= ids[k - 1])
      r.fail(what + " " + std::to_string(ids[k]) + " does not come after " +
             std::to_string(ids[k - 1]));
  }
  return ids;
}

SavedGraph::Submap read_submap(GraphReader& r, const std::string& name, int32_t nodes) {
  SavedGraph::Submap s;
  s.origin = r.pose(name + "'s origin");
  s.global = r.pose(name + "'s global pose");
  s.first_scan = r.index(nodes, name + "'s first scan");
  s.path_at_start = r.number(name + "'s path");
  s.path_at_end = r.number(name + "'s path");
  s.scan_ids = read_scan_ids(r, nodes, name + "'s scan");
  return s;
}

// A scan goes into at most the two submaps live at its time.
void check_submaps_share_scans_as_the_graph_does(GraphReader& r, const SavedGraph& g) {
  std::vector<uint8_t> in(g.nodes.size(), 0);
  for (size_t i = 0; i < g.submaps.size(); ++i) {
    if (i > 0 && g.submaps[i].first_scan <= g.submaps[i - 1].first_scan)
      r.fail("submap " + std::to_string(i) + " starts no later than the one before");
    for (int id : g.submaps[i].scan_ids)
      if (++in[static_cast<size_t>(id)] > 2)
        r.fail("scan " + std::to_string(id) + " is in more than two submaps");
  }
}

GraphConstraint read_constraint(GraphReader& r, const std::string& name, int32_t nodes,
                                int32_t submaps) {
  GraphConstraint c;
  // Submaps are -1 .. -submaps, as the graph names them.
  c.from = -1 - r.index(submaps, name + "'s submap (-1 - from)");
  c.to = r.index(nodes, name + "'s scan");
  c.measurement = r.pose(name + "'s measurement");
  for (int k = 0; k < 9; ++k) c.information(k / 3, k % 3) = r.number(name + "'s information");
  c.robust = r.get<uint8_t>(name) != 0;
  return c;
}

}  // namespace

void save_graph(const std::string& path, const SavedGraph& g) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot open for writing");
    out.write(kMagic, static_cast<std::streamsize>(sizeof(kMagic) - 1));
    put_pose(out, g.map_from_odom);
    put(out, g.path);
    put(out, g.path_at_last_loop);
    put(out, static_cast<uint64_t>(g.nodes.size()));
    for (const auto& n : g.nodes) {
      put_pose(out, n.local);
      put_pose(out, n.global);
      put(out, n.sensor.x());
      put(out, n.sensor.y());
      put(out, static_cast<uint8_t>(n.inserted));
      put(out, static_cast<uint64_t>(n.points.size()));
      for (const auto& p : n.points) {
        put(out, static_cast<float>(p.x()));
        put(out, static_cast<float>(p.y()));
      }
    }
    put(out, static_cast<uint64_t>(g.submaps.size()));
    for (const auto& s : g.submaps) {
      put_pose(out, s.origin);
      put_pose(out, s.global);
      put(out, static_cast<int32_t>(s.first_scan));
      put(out, s.path_at_start);
      put(out, s.path_at_end);
      put(out, static_cast<uint64_t>(s.scan_ids.size()));
      for (int id : s.scan_ids) put(out, static_cast<int32_t>(id));
    }
    put(out, static_cast<uint64_t>(g.constraints.size()));
    for (const auto& c : g.constraints) {
      put(out, static_cast<int32_t>(-1 - c.from));
      put(out, static_cast<int32_t>(c.to));
      put_pose(out, c.measurement);
      for (int k = 0; k < 9; ++k) put(out, c.information(k / 3, k % 3));
      put(out, static_cast<uint8_t>(c.robust));
    }
    put(out, static_cast<uint64_t>(g.window.size()));
    for (int id : g.window) put(out, static_cast<int32_t>(id));
    out.write(kEnd, static_cast<std::streamsize>(sizeof(kEnd) - 1));
    if (!out.flush()) throw std::runtime_error(tmp + ": write failed");
  });
}

SavedGraph load_graph(const std::string& path) {
  GraphReader r(path);
  r.expect(kMagic, "not a slamnav graph (bad header)");
  SavedGraph g;
  g.map_from_odom = r.pose("map_from_odom");
  g.path = r.number("the path");
  g.path_at_last_loop = r.number("the path");
  // Ids are int32 in the file: a count beyond cannot be named by them.
  const auto id_count = [&](uint64_t n, const char* what) {
    if (n > static_cast<uint64_t>(INT32_MAX)) r.fail(std::string("too many ") + what);
    return static_cast<int32_t>(n);
  };
  const int32_t nodes = id_count(r.count(kNodeBytes, "the scan count"), "scans");
  g.nodes.reserve(static_cast<size_t>(nodes));
  for (int32_t i = 0; i < nodes; ++i) g.nodes.push_back(read_node(r, "scan " + std::to_string(i)));
  const int32_t submaps = id_count(r.count(kSubmapBytes, "the submap count"), "submaps");
  for (int32_t i = 0; i < submaps; ++i)
    g.submaps.push_back(read_submap(r, "submap " + std::to_string(i), nodes));
  check_submaps_share_scans_as_the_graph_does(r, g);
  const uint64_t constraints = r.count(kConstraintBytes, "the constraint count");
  for (uint64_t i = 0; i < constraints; ++i)
    g.constraints.push_back(read_constraint(r, "constraint " + std::to_string(i), nodes, submaps));
  g.window = read_scan_ids(r, nodes, "a local map scan");
  r.expect(kEnd, "truncated (no end marker)");
  r.expect_end();
  return g;
}

}  // namespace slamnav::mapper
