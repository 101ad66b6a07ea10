#include "slamnav/common/depth_frame_check.hpp"

#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_convert.hpp"

namespace slamnav {

std::optional<DepthImage> DepthFrameCheck::accept(const depth_image_t& message, LcmNode& node) {
  DepthImage frame = from_message(message);
  const std::string problem = depth_frame_problem(frame);
  if (!problem.empty()) {
    if (problem != last_problem_)
      node.report_error(std::string(channels::kDepthImage) + " from '" + message.camera +
                        "' refused: " + problem);
    last_problem_ = problem;
    return std::nullopt;
  }
  return frame;
}

}  // namespace slamnav
