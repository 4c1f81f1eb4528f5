#include "rs_symbol_grounding/cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rs_symbol_grounding/validation.hpp"

namespace rs_symbol_grounding {

namespace {

std::string size(int height, int width) {
  return std::to_string(height) + "x" + std::to_string(width);
}

void check(const ImageView<float>& depth, const ImageView<std::uint8_t>& rgb,
           const Intrinsics& intrinsics, const FilterConfig& filter) {
  if (depth.data == nullptr || depth.height <= 0 || depth.width <= 0)
    throw std::invalid_argument("empty depth image");
  if (depth.channels != 1)
    throw std::invalid_argument("depth image must have 1 channel, not " +
                                std::to_string(depth.channels));
  if (rgb.data == nullptr || rgb.height <= 0 || rgb.width <= 0)
    throw std::invalid_argument("empty colour image");
  if (rgb.channels != 3)
    throw std::invalid_argument("colour image must have 3 channels, not " +
                                std::to_string(rgb.channels));
  if (rgb.height != depth.height || rgb.width != depth.width)
    throw std::invalid_argument("colour image is " + size(rgb.height, rgb.width) +
                                " but depth image is " + size(depth.height, depth.width));
  checkIntrinsics(intrinsics);
  checkFilter(filter);
  const std::size_t pixels = static_cast<std::size_t>(depth.height) * depth.width;
  if (std::none_of(depth.data, depth.data + pixels, [](float z) { return std::isfinite(z); }))
    throw std::invalid_argument("depth image has no valid (finite) pixel");
}

}  // namespace

CameraPose nominalCameraPose(const FilterConfig& filter) {
  // Optical axes in the floor frame (x forward, y left, z up), the camera pitched down:
  // x_optical = -y, y_optical = (-sin p, 0, -cos p), z_optical = (cos p, 0, -sin p).
  const double p = filter.camera_pitch_deg * M_PI / 180.0;
  const double c = std::cos(p), s = std::sin(p);
  CameraPose pose;
  pose.matrix << 0, -s, c, 0, -1, 0, 0, 0, 0, -c, -s, filter.camera_height, 0, 0, 0, 1;
  return pose;
}

Cloud::Ptr cloudFromRgbd(const ImageView<float>& depth, const ImageView<std::uint8_t>& rgb,
                         const Intrinsics& intrinsics, const FilterConfig& filter,
                         const CameraPose& camera_pose) {
  auto cloud = Cloud::Ptr(new Cloud);
  cloudFromRgbd(depth, rgb, intrinsics, filter, camera_pose, *cloud);
  return cloud;
}

void cloudFromRgbd(const ImageView<float>& depth, const ImageView<std::uint8_t>& rgb,
                   const Intrinsics& intrinsics, const FilterConfig& filter,
                   const CameraPose& camera_pose, Cloud& cloud) {
  check(depth, rgb, intrinsics, filter);
  const int s = filter.stride;
  // In 64 bits from the first sum: no overflow for any stride.
  const int rows = static_cast<int>((static_cast<long long>(depth.height) + s - 1) / s);
  const int cols = static_cast<int>((static_cast<long long>(depth.width) + s - 1) / s);
  cloud.resize(static_cast<std::size_t>(rows) * cols);  // keeps its memory between frames
  cloud.width = cols;
  cloud.height = rows;
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // A point's forward distance and height in the reference frame: rows 0 and 2 of the pose.
  const Eigen::Vector4f forward_row = camera_pose.matrix.row(0).transpose().cast<float>();
  const Eigen::Vector4f height_row = camera_pose.matrix.row(2).transpose().cast<float>();
  const float max_forward = static_cast<float>(filter.max_forward);
  const float floor_tolerance = static_cast<float>(filter.floor_tolerance);
  const bool remove_floor = filter.floor_tolerance > 0.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int v = r * s, u = c * s;
      const std::size_t pixel = static_cast<std::size_t>(v) * depth.width + u;
      const float z = depth.data[pixel];
      pcl::PointXYZRGB& p = cloud[static_cast<std::size_t>(r) * cols + c];
      const std::uint8_t* colour = rgb.data + 3 * pixel;
      p.r = colour[0];
      p.g = colour[1];
      p.b = colour[2];
      // The pass-through depth limit of the pre-filter: outside it the point is NaN.
      if (!std::isfinite(z) || z < filter.min_depth || z > filter.max_depth) {
        p.x = p.y = p.z = nan;
        continue;
      }
      p.x = static_cast<float>((u - intrinsics.cx) * z / intrinsics.fx);
      p.y = static_cast<float>((v - intrinsics.cy) * z / intrinsics.fy);
      p.z = z;
      const Eigen::Vector4f q(p.x, p.y, p.z, 1.0f);
      // A pixel far off the principal point of a tiny focal length has no finite x or y.
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || forward_row.dot(q) > max_forward ||
          (remove_floor && height_row.dot(q) < floor_tolerance)) {
        p.x = p.y = p.z = nan;
        continue;
      }
    }
  }
}

}  // namespace rs_symbol_grounding
