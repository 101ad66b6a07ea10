#pragma once
// Text files the offline tools exchange:
//  - trajectories: one pose per line, "t x y theta" (t in seconds, the log's own clock);
//  - relations (Kuemmerle et al. 2009): "t1 t2 x y z roll pitch yaw", the motion from the
//    pose at t1 to the pose at t2 in the frame of the first.
#include <string>
#include <vector>

#include "dataset.hpp"

namespace slamnav::eval {

struct Relation {
  int64_t t1 = 0;  // us
  int64_t t2 = 0;
  Pose2 motion;
};

void write_trajectory(const std::string& path, const Trajectory& trajectory);
// The poses in the file's order. Skips and reports bad lines in `report`; throws ReadError
// when nothing valid is left.
Trajectory read_trajectory(const std::string& path, ReadReport* report = nullptr);
void write_relations(const std::string& path, const std::vector<Relation>& relations);
std::vector<Relation> read_relations(const std::string& path, ReadReport* report = nullptr);

}  // namespace slamnav::eval
