#include "plot.hpp"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "slamnav/common/png_image.hpp"

namespace slamnav::eval {

void write_trajectory_plot(const std::string& path, const Trajectory& estimate,
                           const Trajectory& reference, const std::string& title) {
  constexpr int kSize = 600;
  constexpr int kMargin = 30;
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  for (const auto* t : {&estimate, &reference}) {
    for (const auto& p : *t) {
      min_x = std::min(min_x, p.pose.x);
      max_x = std::max(max_x, p.pose.x);
      min_y = std::min(min_y, p.pose.y);
      max_y = std::max(max_y, p.pose.y);
    }
  }
  const double span = std::max({max_x - min_x, max_y - min_y, 1.0});
  const double scale = (kSize - 2 * kMargin) / span;
  auto pixel = [&](const Pose2& p) {
    return cv::Point(kMargin + static_cast<int>((p.x - min_x) * scale),
                     kSize - kMargin - static_cast<int>((p.y - min_y) * scale));
  };
  cv::Mat image(kSize, kSize, CV_8UC3, cv::Scalar(255, 255, 255));
  auto draw = [&](const Trajectory& t, const cv::Scalar& colour) {
    for (size_t i = 1; i < t.size(); ++i)
      cv::line(image, pixel(t[i - 1].pose), pixel(t[i].pose), colour, 1, cv::LINE_AA);
  };
  draw(reference, cv::Scalar(0, 0, 0));
  draw(estimate, cv::Scalar(0, 0, 220));
  cv::line(image, {kMargin, kSize - 12}, {kMargin + static_cast<int>(scale), kSize - 12},
           cv::Scalar(0, 0, 0), 2);
  cv::putText(image, "1 m", {kMargin + static_cast<int>(scale) + 5, kSize - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  cv::putText(image, title, {8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
  write_png(path, image.cols, image.rows, PixelFormat::kBgr, image.data, image.step);
}

}  // namespace slamnav::eval
