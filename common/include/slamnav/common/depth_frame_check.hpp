#pragma once
// A DEPTH_IMAGE message taken in by a service: converted, checked (depth_frame_problem), and
// refused with an error once per kind of fault rather than at the camera's rate.
#include <optional>
#include <string>

#include "slamnav/common/depth_image.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/depth_image_t.hpp"

namespace slamnav {

class DepthFrameCheck {
 public:
  std::optional<DepthImage> accept(const depth_image_t& message, LcmNode& node);

 private:
  std::string last_problem_;
};

}  // namespace slamnav
