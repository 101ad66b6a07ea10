// The evaluation's other inputs (the first byte picks one): a trajectory file, a Freiburg
// relations file and a g2o pose graph. Each is read or refused with ReadError, nothing else;
// what is read is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "evaluation/line_reader.hpp"
#include "evaluation/pose_graph.hpp"
#include "evaluation/trajectory_io.hpp"
#include "fuzz_support.hpp"

using namespace slamnav::eval;

namespace {

bool finite(const slamnav::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

void read_one(int which, const uint8_t* data, size_t size) {
  if (which == 0) {
    for (const StampedPose& p :
         read_trajectory(slamnav::fuzz::write_input("poses.txt", data, size)))
      if (!finite(p.pose)) __builtin_trap();
  } else if (which == 1) {
    for (const Relation& r :
         read_relations(slamnav::fuzz::write_input("run.relations", data, size)))
      if (!finite(r.motion)) __builtin_trap();
  } else {
    const PoseGraph g = read_g2o(slamnav::fuzz::write_input("graph.g2o", data, size));
    for (const auto& [id, pose] : g.vertices)
      if (!finite(pose)) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  try {
    read_one(data[0] % 3, data + 1, size - 1);
  } catch (const ReadError&) {
  }
  return 0;
}
