#include "render.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "slamnav/common/png_image.hpp"

namespace slamnav::sim {

void render_world(const std::string& path, const World& world,
                  const std::vector<TruthSample>& truth, double pixels_per_m) {
  const auto bounds = world.bounds();
  const Eigen::Vector2d lo = bounds.first, hi = bounds.second;  // clang 14 cannot capture bindings
  const int margin = 10;
  const int width = static_cast<int>((hi.x() - lo.x()) * pixels_per_m) + 2 * margin;
  const int height = static_cast<int>((hi.y() - lo.y()) * pixels_per_m) + 2 * margin;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(margin + static_cast<int>((p.x() - lo.x()) * pixels_per_m),
                     height - margin - static_cast<int>((p.y() - lo.y()) * pixels_per_m));
  };
  for (const auto& s : world.segments)
    cv::line(image, px(s.a), px(s.b), s.glass ? cv::Scalar(200, 160, 0) : cv::Scalar(0, 0, 0), 2);
  for (const auto& c : world.circles) {
    cv::circle(image, px(c.centre), std::max(2, static_cast<int>(c.radius * pixels_per_m)),
               cv::Scalar(0, 0, 0), -1);
  }
  for (size_t i = 1; i < truth.size(); ++i) {
    cv::line(image, px(truth[i - 1].pose.translation()), px(truth[i].pose.translation()),
             cv::Scalar(200, 60, 0), 1, cv::LINE_AA);
  }
  write_png(path, image.cols, image.rows, PixelFormat::kBgr, image.data, image.step);
}

}  // namespace slamnav::sim
