// An organised XYZRGB cloud from a depth and a colour image (thesis 7.4: "the pointcloud
// data extracted from the overlapping color and depth frames").
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>

#include "rs_symbol_grounding/config.hpp"

namespace rs_symbol_grounding {

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

// A row-major image that the caller owns; channels is 1 for depth, 3 for colour.
template <typename T>
struct ImageView {
  const T* data = nullptr;
  int height = 0;
  int width = 0;
  int channels = 1;
};

// Back-projects every stride-th pixel: x = (u - cx) z / fx, y = (v - cy) z / fy in the
// optical frame. Depth outside [min_depth, max_depth] or not finite gives a NaN point;
// so does a point farther than max_forward ahead of the reference frame of camera_pose,
// or on its floor (FilterConfig). The cloud stays in the optical frame and organised
// (height / stride rows), and may hold no valid point at all. Throws std::invalid_argument for an
// empty image, images of different sizes, a colour image without 3 channels, a
// non-positive focal length or stride, and a depth image without one finite pixel.
Cloud::Ptr cloudFromRgbd(const ImageView<float>& depth, const ImageView<std::uint8_t>& rgb,
                         const Intrinsics& intrinsics, const FilterConfig& filter,
                         const CameraPose& camera_pose);

// The same into `cloud`, whose memory is reused when it had the size before.
void cloudFromRgbd(const ImageView<float>& depth, const ImageView<std::uint8_t>& rgb,
                   const Intrinsics& intrinsics, const FilterConfig& filter,
                   const CameraPose& camera_pose, Cloud& cloud);

}  // namespace rs_symbol_grounding
