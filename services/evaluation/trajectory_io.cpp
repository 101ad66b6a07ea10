#include "trajectory_io.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "line_reader.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::eval {
namespace {

using File = std::unique_ptr<FILE, int (*)(FILE*)>;

File open_for_writing(const std::string& path) {
  File f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw ReadError(path + ": cannot write");
  return f;
}

// Reads lines of exactly `columns` numbers.
template <class Row>
void read_numbers(const std::string& path, size_t columns, ReadReport* report, Row row) {
  ReadReport local;
  read_number_rows(path, columns, report ? *report : local, row);
}

}  // namespace

void write_trajectory(const std::string& path, const Trajectory& trajectory) {
  auto f = open_for_writing(path);
  for (const auto& p : trajectory) {
    // Microsecond times and full double precision for the pose.
    std::fprintf(f.get(), "%.6f %.17g %.17g %.17g\n", to_seconds(p.utime), p.pose.x, p.pose.y,
                 p.pose.theta);
  }
}

Trajectory read_trajectory(const std::string& path, ReadReport* report) {
  Trajectory t;
  read_numbers(path, 4, report, [&](const std::vector<double>& v) {
    t.push_back({to_microseconds(v[0]), {v[1], v[2], v[3]}});
  });
  if (t.empty()) throw ReadError(path + ": no 't x y theta' line in this trajectory file");
  return t;
}

void write_relations(const std::string& path, const std::vector<Relation>& relations) {
  auto f = open_for_writing(path);
  for (const auto& r : relations) {
    std::fprintf(f.get(), "%.6f %.6f %.17g %.17g 0 0 0 %.17g\n", to_seconds(r.t1), to_seconds(r.t2),
                 r.motion.x, r.motion.y, r.motion.theta);
  }
}

std::vector<Relation> read_relations(const std::string& path, ReadReport* report) {
  std::vector<Relation> out;
  read_numbers(path, 8, report, [&](const std::vector<double>& v) {
    out.push_back({to_microseconds(v[0]), to_microseconds(v[1]), {v[2], v[3], v[7]}});
  });
  if (out.empty())
    throw ReadError(path + ": no 't1 t2 x y z roll pitch yaw' line in this relations file");
  return out;
}

}  // namespace slamnav::eval
