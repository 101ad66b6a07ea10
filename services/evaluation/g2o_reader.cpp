#include "line_reader.hpp"
#include "pose_graph.hpp"

namespace slamnav::eval {

PoseGraph read_g2o(const std::string& path) {
  PoseGraph g;
  LineReader in(path);
  std::string line;
  size_t recognised = 0;
  while (in.next(line)) {
    ++g.report.lines;
    const auto f = split_fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    std::vector<double> v;
    auto numbers = [&](size_t from, size_t count) {
      v.assign(count, 0.0);
      if (f.size() != from + count) return false;
      for (size_t i = 0; i < count; ++i) {
        if (!parse_double(f[from + i], v[i])) return false;
      }
      return true;
    };
    if (f[0] == "VERTEX_SE2") {
      long id = 0;
      if (f.size() != 5 || !parse_int(f[1], id) || !numbers(2, 3)) {
        g.report.skip(path, in.line_number(), "VERTEX_SE2 needs an id and x y theta");
        continue;
      }
      g.vertices[static_cast<int>(id)] = {v[0], v[1], v[2]};
      ++recognised;
    } else if (f[0] == "EDGE_SE2") {
      long from = 0, to = 0;
      if (f.size() != 12 || !parse_int(f[1], from) || !parse_int(f[2], to) || !numbers(3, 9)) {
        g.report.skip(path, in.line_number(),
                      "EDGE_SE2 needs i j dx dy dtheta and 6 information values");
        continue;
      }
      GraphConstraint e;
      e.from = static_cast<int>(from);
      e.to = static_cast<int>(to);
      e.measurement = {v[0], v[1], v[2]};
      e.information << v[3], v[4], v[5], v[4], v[6], v[7], v[5], v[7], v[8];
      g.edges.push_back(e);
      ++recognised;
    } else {
      ++g.report.ignored;  // FIX, other vertex types
    }
  }
  if (recognised == 0)
    throw ReadError(path + ": not a g2o 2D pose graph (no VERTEX_SE2 or EDGE_SE2 line)");
  return g;
}

}  // namespace slamnav::eval
